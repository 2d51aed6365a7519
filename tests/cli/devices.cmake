# Process tests of armrehab-cli devices.
# target_sources(cli_tests PRIVATE devices_cli_test.cpp)
