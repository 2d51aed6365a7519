# Research exports (issue 14; docs/exports.md). Two libraries:
# - armrehab_ui_export_logic: the export jobs (session folder, stored sessions
#   of a patient) and the dialog's logic — Qt Core and the database, no
#   widgets; armrehab-cli's `export` command builds on it.
# - armrehab_ui_export: the export dialog (widgets).
add_library(armrehab_ui_export_logic STATIC
  export_job.cpp
  export_job.h
  export_dialog_logic.cpp
  export_dialog_logic.h
)
set_target_properties(armrehab_ui_export_logic PROPERTIES AUTOMOC ON)
target_include_directories(armrehab_ui_export_logic PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(armrehab_ui_export_logic PUBLIC armrehab_core armrehab_db Qt6::Core)
armrehab_set_warnings(armrehab_ui_export_logic)
# `armrehab-cli export` (ui/cli/commands_export.cpp) runs the same jobs.
target_link_libraries(armrehab_cli_lib PUBLIC armrehab_ui_export_logic)

add_library(armrehab_ui_export STATIC
  export_dialog.cpp
  export_dialog.h
)
set_target_properties(armrehab_ui_export PROPERTIES AUTOMOC ON)
target_link_libraries(armrehab_ui_export PUBLIC armrehab_ui_export_logic Qt6::Widgets)
armrehab_set_warnings(armrehab_ui_export)
