# Sensor pairing and the guided calibration wizard (issue 13): the steps'
# logic without widgets (calibration_steps, calibration_wizard_logic) and the
# QWizard that shows it.
add_library(armrehab_ui_calibration STATIC
  calibration_steps.cpp
  calibration_steps.h
  calibration_wizard.cpp
  calibration_wizard.h
  calibration_wizard_logic.cpp
  calibration_wizard_logic.h
)
set_target_properties(armrehab_ui_calibration PROPERTIES AUTOMOC ON)
target_link_libraries(armrehab_ui_calibration
  PUBLIC armrehab_core armrehab_devices armrehab_db armrehab_ui_resources Qt6::Widgets)
armrehab_set_warnings(armrehab_ui_calibration)
