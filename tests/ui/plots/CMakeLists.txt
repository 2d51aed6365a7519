# Live plots: the model alone (ring buffers, robust ROM so far, previous
# session from a real SQLite file) and the charts on the offscreen platform.
add_executable(ui_plots_tests live_plots_test.cpp)
set_target_properties(ui_plots_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_plots_tests PRIVATE armrehab_ui_plots armrehab_widget_test_support Qt6::Test)
armrehab_set_warnings(ui_plots_tests)
add_test(NAME ui.plots COMMAND ui_plots_tests)
set_tests_properties(ui.plots PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
