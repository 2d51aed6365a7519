# Patients: the searchable list, the record editor (undo, validation) and the session history.
add_library(armrehab_ui_patients STATIC
  patient_browser.cpp
  patient_browser.h
  patient_editor.cpp
  patient_editor.h
  patient_widgets.cpp
  patient_widgets.h
)
set_target_properties(armrehab_ui_patients PROPERTIES AUTOMOC ON)
target_include_directories(armrehab_ui_patients PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(armrehab_ui_patients PUBLIC armrehab_core armrehab_db armrehab_ui_alerts armrehab_ui_settings
  Qt6::Core Qt6::Gui Qt6::Widgets)
armrehab_set_warnings(armrehab_ui_patients)
