# devices tests (Shimmer3 emulator, robot link, recording).
add_executable(devices_tests
  shimmer_protocol_test.cpp
  shimmer_driver_test.cpp
  robot_test.cpp
  clock_aligner_test.cpp
  fuzz_corpus_test.cpp
  device_manager_test.cpp
  session_recorder_test.cpp
  sample_source_test.cpp
  live_session_test.cpp
  live_session_object_test.cpp
  reconnect_test.cpp
  session_motion_test.cpp
  shimmer_led_test.cpp
  clock_alignment_test.cpp
  soak_test.cpp
  crc_fault_recovery_test.cpp
  fuzz/fuzz_targets.cpp
  fuzz/fuzz_targets.h
  wait_for.h
)
target_link_libraries(devices_tests PRIVATE armrehab_devices armrehab_qt_gtest_main GTest::gtest)
target_compile_definitions(devices_tests PRIVATE
  ARMREHAB_DEVICES_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus")
armrehab_set_warnings(devices_tests)
gtest_discover_tests(devices_tests DISCOVERY_TIMEOUT 60)

# The recording process session_recorder_test kills, and a recording on a
# controlled clock (tests/devices/session_recorder_helper.cpp).
add_executable(session_recorder_helper session_recorder_helper.cpp)
target_link_libraries(session_recorder_helper PRIVATE armrehab_devices ${CMAKE_DL_LIBS})
armrehab_set_warnings(session_recorder_helper)
add_dependencies(devices_tests session_recorder_helper)
target_compile_definitions(devices_tests PRIVATE
  ARMREHAB_RECORDER_HELPER="$<TARGET_FILE:session_recorder_helper>")
