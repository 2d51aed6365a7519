# Process tests of armrehab-cli db.
target_sources(cli_tests PRIVATE db_cli_test.cpp db_admin_cli_test.cpp)
# db_admin_cli_test reads the SQLite file with Qt's own driver.
find_package(Qt6 REQUIRED COMPONENTS Sql)
target_link_libraries(cli_tests PRIVATE Qt6::Sql)
