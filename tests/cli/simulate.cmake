# Process tests of armrehab-cli simulate.
target_sources(cli_tests PRIVATE simulate_cli_test.cpp)
