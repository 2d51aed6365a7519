# The roulette game: its logic alone, and its drawing on the offscreen platform.
add_executable(ui_game_logic_tests roulette_game_test.cpp)
set_target_properties(ui_game_logic_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_game_logic_tests PRIVATE armrehab_ui_game armrehab_widget_test_support)
armrehab_set_warnings(ui_game_logic_tests)
add_test(NAME ui.game_logic COMMAND ui_game_logic_tests)
set_tests_properties(ui.game_logic PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")

add_executable(ui_game_widget_tests roulette_widget_test.cpp)
set_target_properties(ui_game_widget_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_game_widget_tests PRIVATE armrehab_ui_game armrehab_widget_test_support)
armrehab_set_warnings(ui_game_widget_tests)
add_test(NAME ui.game_widget COMMAND ui_game_widget_tests)
set_tests_properties(ui.game_widget PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")

# The game on the virtual patient's robot stream (the simulation follows the game's order).
add_executable(ui_game_virtual_patient_tests roulette_virtual_patient_test.cpp)
set_target_properties(ui_game_virtual_patient_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_game_virtual_patient_tests PRIVATE armrehab_ui_game armrehab_widget_test_support)
target_compile_definitions(ui_game_virtual_patient_tests PRIVATE
  ARMREHAB_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/tests/core/data/scenarios")
armrehab_set_warnings(ui_game_virtual_patient_tests)
add_test(NAME ui.game_virtual_patient COMMAND ui_game_virtual_patient_tests)
set_tests_properties(ui.game_virtual_patient PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
