# Progress history: the data and logic alone against the seeded patient's
# formulas (series, bands, MDC, change, directions, audited and undoable
# Fugl-Meyer edits), the view's series, hover and click, screenshots (EN/ES).
add_executable(ui_history_tests history_test.cpp)
set_target_properties(ui_history_tests PROPERTIES AUTOMOC ON)
target_include_directories(ui_history_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../report")
target_link_libraries(ui_history_tests PRIVATE armrehab_ui_history armrehab_widget_test_support Qt6::Test)
armrehab_set_warnings(ui_history_tests)
add_test(NAME ui.history COMMAND ui_history_tests)
set_tests_properties(ui.history PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
