# Progress history (issue 14). Two libraries:
# - armrehab_ui_history_logic: the patient's progress data and the history
#   view's logic (Qt Core/Gui, no widgets); the printed report (ui/report)
#   and armrehab-cli build on it.
# - armrehab_ui_history: the widgets (Qt Charts) that show it.
add_library(armrehab_ui_history_logic STATIC
  history_logic.cpp
  history_logic.h
  progress_data.cpp
  progress_data.h
)
set_target_properties(armrehab_ui_history_logic PROPERTIES AUTOMOC ON)
target_include_directories(armrehab_ui_history_logic PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(armrehab_ui_history_logic PUBLIC armrehab_core armrehab_db Qt6::Core Qt6::Gui)
armrehab_set_warnings(armrehab_ui_history_logic)

add_library(armrehab_ui_history STATIC
  history_view.cpp
  history_view.h
)
set_target_properties(armrehab_ui_history PROPERTIES AUTOMOC ON)
target_link_libraries(armrehab_ui_history
  PUBLIC armrehab_ui_history_logic armrehab_ui_alerts Qt6::Widgets Qt6::Charts)
armrehab_set_warnings(armrehab_ui_history)
