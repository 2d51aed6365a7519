# Trunk-compensation alerts: the live monitor (logic, Qt Core), the banner,
# the optional sound (Qt Multimedia, silent without audio output) and the
# compensation map per target direction.
add_library(armrehab_ui_alerts STATIC
  alert_sound.cpp
  alert_sound.h
  compensation_banner.cpp
  compensation_banner.h
  compensation_levels.cpp
  compensation_levels.h
  compensation_map.cpp
  compensation_map.h
  compensation_monitor.cpp
  compensation_monitor.h
)
set_target_properties(armrehab_ui_alerts PROPERTIES AUTOMOC ON)
target_include_directories(armrehab_ui_alerts PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(armrehab_ui_alerts
  PUBLIC armrehab_core armrehab_db Qt6::Core Qt6::Widgets
  PRIVATE Qt6::Multimedia)
armrehab_set_warnings(armrehab_ui_alerts)
