# Process tests of armrehab-cli reconstruct and rom.
target_sources(cli_tests PRIVATE reconstruct_cli_test.cpp)
target_sources(cli_tests PRIVATE rom_events_cli_test.cpp)
