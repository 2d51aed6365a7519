# Process tests of armrehab-cli orient.
target_sources(cli_tests PRIVATE orient_cli_test.cpp)
