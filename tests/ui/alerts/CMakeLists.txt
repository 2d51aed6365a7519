# Compensation alerts: the monitor alone on synthetic displacement ramps and
# spikes, the banner's and the map's pixels from their geometry, the sound
# without an audio device (offscreen), screenshots (EN/ES).
add_executable(ui_alerts_tests alerts_test.cpp)
set_target_properties(ui_alerts_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_alerts_tests PRIVATE armrehab_ui_alerts armrehab_widget_test_support
  Qt6::Test Qt6::Multimedia)
armrehab_set_warnings(ui_alerts_tests)
add_test(NAME ui.alerts COMMAND ui_alerts_tests)
set_tests_properties(ui.alerts PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
