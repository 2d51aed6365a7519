# The live feed (ui/live) on its own: its playout (history, interpolation,
# display clock) and the feed end to end on the virtual patient, driven by a
# simulated session clock (no wall clock, no event loop).
add_executable(ui_live_feed_tests live_feed_test.cpp)
set_target_properties(ui_live_feed_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_live_feed_tests PRIVATE armrehab_ui_live armrehab_widget_test_support)
armrehab_set_warnings(ui_live_feed_tests)
add_test(NAME ui.live_feed COMMAND ui_live_feed_tests)
set_tests_properties(ui.live_feed PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
