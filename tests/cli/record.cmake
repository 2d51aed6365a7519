# Process tests of armrehab-cli record / recover against the device tools
# (armrehab-shimmer-emu ×2 and armrehab-robot-sim replaying a simulated session).
target_sources(cli_tests PRIVATE record_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE Qt6::Network armrehab_devices)
target_compile_definitions(cli_tests PRIVATE
  ARMREHAB_SHIMMER_EMU_PATH="$<TARGET_FILE:armrehab-shimmer-emu>"
  ARMREHAB_ROBOT_SIM_PATH="$<TARGET_FILE:armrehab-robot-sim>")
add_dependencies(cli_tests armrehab-shimmer-emu armrehab-robot-sim)
