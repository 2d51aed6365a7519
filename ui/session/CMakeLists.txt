# The session runner (state machine, no widgets) and the session page.
add_library(armrehab_ui_session STATIC
  session_page.cpp
  session_page.h
  session_runner.cpp
  session_summary_dialog.cpp
  session_summary_dialog.h
  session_runner.h
  scripted_session_source.cpp
  scripted_session_source.h
  trial_analysis.cpp
  trial_analysis.h
  trial_summary_widget.cpp
  trial_summary_widget.h
  virtual_session.cpp
  virtual_session.h
)
set_target_properties(armrehab_ui_session PROPERTIES AUTOMOC ON)
target_link_libraries(armrehab_ui_session
  PUBLIC armrehab_ui_live armrehab_core armrehab_devices armrehab_db Qt6::Widgets)
foreach(feature game export calibration)
  if(TARGET armrehab_ui_${feature})
    target_link_libraries(armrehab_ui_session PUBLIC armrehab_ui_${feature})
  endif()
endforeach()
armrehab_set_warnings(armrehab_ui_session)
