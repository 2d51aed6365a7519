# devices: hardware links turned into timestamped samples on the session clock.
# May use core and Qt Core/Network/Bluetooth/SerialPort — never Widgets or VTK.
add_library(armrehab_devices STATIC
  link_inventory.cpp
  link_inventory.h
  shimmer/shimmer_protocol.cpp
  shimmer/shimmer_protocol.h
)
add_library(ArmRehab::devices ALIAS armrehab_devices)
set_target_properties(armrehab_devices PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(armrehab_devices
  PUBLIC armrehab_core Qt6::Core Qt6::Network Qt6::Bluetooth Qt6::SerialPort)
armrehab_set_warnings(armrehab_devices)
