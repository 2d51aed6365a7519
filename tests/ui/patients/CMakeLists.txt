# Patients: search/filter/sort, the record editor (validation, undo, audited save), session history.
add_executable(ui_patients_tests patients_test.cpp)
set_target_properties(ui_patients_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_patients_tests PRIVATE armrehab_ui_patients armrehab_ui_accounts armrehab_widget_test_support Qt6::Test)
armrehab_set_warnings(ui_patients_tests)
add_test(NAME ui.patients COMMAND ui_patients_tests)
set_tests_properties(ui.patients PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")

# The whole window applies the chosen patient's compensation levels (issue 10).
add_executable(ui_patient_levels_window_tests patient_levels_window_test.cpp)
set_target_properties(ui_patient_levels_window_tests PROPERTIES AUTOMOC ON)
target_include_directories(ui_patient_levels_window_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(ui_patient_levels_window_tests PRIVATE armrehab_qtest_main)
armrehab_set_warnings(ui_patient_levels_window_tests)
add_test(NAME ui.patient_levels_window COMMAND ui_patient_levels_window_tests)
set_tests_properties(ui.patient_levels_window PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
