# Process tests of armrehab-cli db.
target_sources(cli_tests PRIVATE db_cli_test.cpp)
