# core tests: GoogleTest only, no Qt at all (a Qt include here must not build).
# Each module adds its test sources in tests/core/<module>.cmake.
add_executable(core_tests
  version_test.cpp
)
target_link_libraries(core_tests PRIVATE armrehab_core GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE
  ARMREHAB_SHARED_DIR="${ARMREHAB_SHARED_DIR}"
  ARMREHAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
armrehab_set_warnings(core_tests)

foreach(module io kinematics orientation session simulation reconstruction analysis export)
  include("${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake")
endforeach()

gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
