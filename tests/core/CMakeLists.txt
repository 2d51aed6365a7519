# core tests: GoogleTest only, no Qt at all (a Qt include here must not build).
add_executable(core_tests
  version_test.cpp
)
target_link_libraries(core_tests PRIVATE armrehab_core GTest::gtest_main)
armrehab_set_warnings(core_tests)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
