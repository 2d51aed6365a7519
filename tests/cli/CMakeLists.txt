# armrehab-cli run as a process, one fragment per command group.
# Fragments add gtest sources to cli_tests; the executables' paths are given
# as compile definitions.
add_executable(cli_tests cli_runner.cpp cli_runner.h)
target_link_libraries(cli_tests PRIVATE armrehab_qt_gtest_main Qt6::Core armrehab_core)
target_compile_definitions(cli_tests PRIVATE
  ARMREHAB_CLI_PATH="$<TARGET_FILE:armrehab-cli>"
  ARMREHAB_SHARED_DIR="${ARMREHAB_SHARED_DIR}"
  ARMREHAB_CLI_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(cli_tests armrehab-cli)
armrehab_set_warnings(cli_tests)

foreach(group orient simulate reconstruct devices record db help privacy report export)
  include("${CMAKE_CURRENT_SOURCE_DIR}/${group}.cmake")
endforeach()

gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
