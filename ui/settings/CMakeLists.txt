# Application settings: a QSettings-backed logic object (no widgets) and its dialog.
add_library(armrehab_ui_settings STATIC
  app_settings.cpp
  app_settings.h
  settings_dialog.cpp
  settings_dialog.h
)
set_target_properties(armrehab_ui_settings PROPERTIES AUTOMOC ON)
target_include_directories(armrehab_ui_settings PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(armrehab_ui_settings PUBLIC Qt6::Core Qt6::Gui Qt6::Widgets)
armrehab_set_warnings(armrehab_ui_settings)
