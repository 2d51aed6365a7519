# Accounts: log-in, first run, user management, lockout, idle lock (offscreen, real SQLite file).
add_executable(ui_accounts_tests accounts_test.cpp)
set_target_properties(ui_accounts_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_accounts_tests PRIVATE armrehab_ui_accounts armrehab_widget_test_support Qt6::Test)
armrehab_set_warnings(ui_accounts_tests)
add_test(NAME ui.accounts COMMAND ui_accounts_tests)
set_tests_properties(ui.accounts PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
