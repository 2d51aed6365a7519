# The roulette game for the patient: the logic (RouletteGame, no widgets, no
# Qt) and its QPainter drawing (RouletteWidget, RouletteWindow).
add_library(armrehab_ui_game STATIC
  roulette_game.cpp
  roulette_game.h
  roulette_widget.cpp
  roulette_widget.h
  roulette_window.cpp
  roulette_window.h
)
set_target_properties(armrehab_ui_game PROPERTIES AUTOMOC ON)
target_include_directories(armrehab_ui_game PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(armrehab_ui_game PUBLIC armrehab_core Qt6::Core Qt6::Gui Qt6::Widgets)
armrehab_set_warnings(armrehab_ui_game)
