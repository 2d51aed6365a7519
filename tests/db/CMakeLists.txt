# db tests: every engine-parameterised test runs on SQLite and on the
# PostgreSQL server named by ARMREHAB_TEST_PG_* (scripts/test.d/pre-postgres.sh).
add_executable(db_test_helper db_test_helper.cpp)
target_link_libraries(db_test_helper PRIVATE armrehab_db)
armrehab_set_warnings(db_test_helper)

add_executable(db_tests
  database_test.cpp
  models_test.cpp
  password_test.cpp
  process_test.cpp
  repository_test.cpp
  schema_test.cpp
  session_fixture.h
  sensor_store_test.cpp
  session_import_test.cpp
  test_support.cpp
  test_support.h
  users_test.cpp
)
target_link_libraries(db_tests PRIVATE armrehab_db armrehab_qt_gtest_main Qt6::Sql Qt6::Test)
target_compile_definitions(db_tests PRIVATE ARMREHAB_DB_TEST_HELPER="$<TARGET_FILE:db_test_helper>")
add_dependencies(db_tests db_test_helper)
armrehab_set_warnings(db_tests)
gtest_discover_tests(db_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}")

if(ARMREHAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(db_bench db_bench.cpp)
  target_link_libraries(db_bench PRIVATE armrehab_db benchmark::benchmark)
  armrehab_set_warnings(db_bench)
endif()
