# Device tools: emulator and simulator executables (thin mains over library code).
add_library(armrehab_device_tools STATIC tool_session.cpp tool_session.h)
target_link_libraries(armrehab_device_tools PUBLIC armrehab_devices)
armrehab_set_warnings(armrehab_device_tools)

add_executable(armrehab-shimmer-emu shimmer_emu_main.cpp shimmer_emu_app.cpp shimmer_emu_app.h)
target_link_libraries(armrehab-shimmer-emu PRIVATE armrehab_device_tools)
armrehab_set_warnings(armrehab-shimmer-emu)

add_executable(armrehab-robot-sim robot_sim_main.cpp robot_sim_app.cpp robot_sim_app.h)
target_link_libraries(armrehab-robot-sim PRIVATE armrehab_device_tools)
armrehab_set_warnings(armrehab-robot-sim)
