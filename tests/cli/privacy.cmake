# Private files: the CLI under umask 022 (process tests) and the log of
# ui/app_environment (a small test program of its own, Qt Core only).
target_sources(cli_tests PRIVATE privacy_cli_test.cpp)

add_executable(appenv_privacy_tests privacy_appenv_test.cpp)
target_link_libraries(appenv_privacy_tests PRIVATE armrehab_appenv armrehab_qt_gtest_main Qt6::Core)
target_include_directories(appenv_privacy_tests PRIVATE "${PROJECT_SOURCE_DIR}")
armrehab_set_warnings(appenv_privacy_tests)
gtest_discover_tests(appenv_privacy_tests DISCOVERY_TIMEOUT 60)
