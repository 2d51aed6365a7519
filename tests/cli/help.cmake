# Help, command groups, exit codes, bash completion and the man page of armrehab-cli.
target_sources(cli_tests PRIVATE help_cli_test.cpp)
target_compile_definitions(cli_tests PRIVATE ARMREHAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
