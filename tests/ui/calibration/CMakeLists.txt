# The calibration wizard (issue 13): logic on a virtual patient with a known
# sensor distortion, the bad cases, the wizard on the Shimmer3 emulators
# (pseudo-terminals), screenshots of every page in English and Spanish.
add_executable(ui_calibration_tests calibration_wizard_test.cpp)
set_target_properties(ui_calibration_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_calibration_tests PRIVATE armrehab_ui_calibration armrehab_widget_test_support)
armrehab_set_warnings(ui_calibration_tests)
add_test(NAME ui.calibration_wizard COMMAND ui_calibration_tests)
set_tests_properties(ui.calibration_wizard PROPERTIES
  ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
