# Process tests of armrehab-cli report (the printed progress report, PDF).
target_sources(cli_tests PRIVATE report_cli_test.cpp)
# The test seeds its clinic database with the report tests' patient.
target_link_libraries(cli_tests PRIVATE armrehab_db)
target_include_directories(cli_tests PRIVATE "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/tests/ui/report")
