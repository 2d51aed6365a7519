add_executable(db_tests
  database_test.cpp
)
target_link_libraries(db_tests PRIVATE armrehab_db armrehab_qt_gtest_main Qt6::Sql)
armrehab_set_warnings(db_tests)
gtest_discover_tests(db_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}")
