# Settings: defaults from the clinical reference, validation, persistence, the dialog.
add_executable(ui_settings_tests settings_test.cpp)
set_target_properties(ui_settings_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_settings_tests PRIVATE armrehab_ui_settings armrehab_widget_test_support Qt6::Test)
armrehab_set_warnings(ui_settings_tests)
add_test(NAME ui.settings COMMAND ui_settings_tests)
set_tests_properties(ui.settings PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
