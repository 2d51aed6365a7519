# devices: hardware links turned into timestamped samples on the session clock.
# May use core and Qt Core/Network/Bluetooth/SerialPort — never Widgets or VTK.
add_library(armrehab_devices STATIC
  link_inventory.cpp
  link_inventory.h
  device_manager.cpp
  device_manager.h
  live_session.cpp
  live_session.h
  clock/clock_aligner.cpp
  clock/clock_aligner.h
  clock/emulated_clock.cpp
  clock/emulated_clock.h
  shimmer/shimmer_protocol.cpp
  shimmer/shimmer_protocol.h
  shimmer/shimmer_capture.cpp
  shimmer/shimmer_capture.h
  shimmer/shimmer_capture_decoder.cpp
  shimmer/shimmer_capture_decoder.h
  shimmer/shimmer_emulator.cpp
  shimmer/shimmer_emulator.h
  shimmer/shimmer_emulator_pty.cpp
  shimmer/shimmer_emulator_pty.h
  shimmer/shimmer_driver.cpp
  shimmer/shimmer_driver.h
  shimmer/session_motion.cpp
  shimmer/session_motion.h
  robot/robot_protocol.cpp
  robot/robot_protocol.h
  robot/robot_link.cpp
  robot/robot_link.h
  robot/robot_simulator.cpp
  robot/robot_simulator.h
  robot/replay_path.cpp
  robot/replay_path.h
  recording/session_recorder.cpp
  recording/session_recorder.h
  sources/sample_source.cpp
  sources/sample_source.h
  sources/session_replay_source.cpp
  sources/session_replay_source.h
  sources/virtual_patient_source.cpp
  sources/virtual_patient_source.h
  sources/live_device_source.cpp
  sources/live_device_source.h
  recording/session_recording.cpp
  recording/session_recording.h
)
add_library(ArmRehab::devices ALIAS armrehab_devices)
set_target_properties(armrehab_devices PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(armrehab_devices
  PUBLIC armrehab_core Qt6::Core Qt6::Network Qt6::Bluetooth Qt6::SerialPort
  PRIVATE util)
armrehab_set_warnings(armrehab_devices)

add_subdirectory(tools)
if(ARMREHAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
