# Live plots: the model alone (ring buffers, robust ROM so far, previous
# session from a real SQLite file) and the charts on the offscreen platform.
add_executable(ui_plots_tests live_plots_test.cpp)
set_target_properties(ui_plots_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_plots_tests PRIVATE armrehab_ui_plots armrehab_widget_test_support Qt6::Test)
armrehab_set_warnings(ui_plots_tests)
add_test(NAME ui.plots COMMAND ui_plots_tests)
set_tests_properties(ui.plots PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")

# Cost per frame and per redraw (a benchmark, not a test):
#   QT_QPA_PLATFORM=offscreen bin/plots_bench [--frames N] [--redraws N]
if(ARMREHAB_BUILD_BENCHMARKS AND TARGET armrehab_ui_alerts)
  add_executable(plots_bench plots_bench.cpp)
  target_link_libraries(plots_bench PRIVATE armrehab_ui_plots armrehab_ui_alerts Qt6::Widgets)
  armrehab_set_warnings(plots_bench)
endif()
