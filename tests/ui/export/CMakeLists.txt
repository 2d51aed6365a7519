# Export dialog: format/destination/pseudonymisation logic, a real export from a
# seeded SQLite database, validation messages; screenshots in English and Spanish.
add_executable(ui_export_tests export_dialog_test.cpp)
set_target_properties(ui_export_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_export_tests PRIVATE armrehab_ui_export armrehab_widget_test_support Qt6::Test)
armrehab_set_warnings(ui_export_tests)
add_test(NAME ui.export COMMAND ui_export_tests)
set_tests_properties(ui.export PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
