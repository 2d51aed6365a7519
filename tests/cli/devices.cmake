# Process tests of armrehab-cli devices (shimmer-decode). Captures are produced
# in the test by the byte-level emulator, whose truth the decoded CSV is checked against.
target_sources(cli_tests PRIVATE devices_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE armrehab_devices)
