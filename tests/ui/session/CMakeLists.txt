# The session runner on its own (no widgets): virtual patient → recording →
# offline analysis → clinic database.
add_executable(ui_session_tests session_runner_test.cpp)
set_target_properties(ui_session_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_session_tests PRIVATE armrehab_ui_session armrehab_widget_test_support)
armrehab_set_warnings(ui_session_tests)
add_test(NAME ui.session_runner COMMAND ui_session_tests)
set_tests_properties(ui.session_runner PROPERTIES
  ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")

# The session runner on paired devices: Shimmer3 emulators (ptys) and the
# robot simulator (UDP), calibrated by the wizard.
add_executable(ui_session_devices_tests session_devices_test.cpp)
set_target_properties(ui_session_devices_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_session_devices_tests PRIVATE armrehab_ui_session armrehab_widget_test_support)
armrehab_set_warnings(ui_session_devices_tests)
add_test(NAME ui.session_devices COMMAND ui_session_devices_tests)
set_tests_properties(ui.session_devices PROPERTIES
  ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")

# A session reconstructed with the wizard's calibration against one with the
# simulator's true calibration (and none): joint RMSE and shoulder heading.
add_executable(ui_wizard_accuracy_tests wizard_accuracy_test.cpp)
set_target_properties(ui_wizard_accuracy_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_wizard_accuracy_tests PRIVATE armrehab_ui_session armrehab_widget_test_support)
armrehab_set_warnings(ui_wizard_accuracy_tests)
add_test(NAME ui.wizard_accuracy COMMAND ui_wizard_accuracy_tests)
set_tests_properties(ui.wizard_accuracy PROPERTIES
  ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
