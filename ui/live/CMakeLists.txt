# Live sources for the window: the feed (source → online reconstruction →
# ArmFrame), the virtual patient shown at start-up, sessions on devices.
add_library(armrehab_ui_live STATIC
  arm_frame.h
  frame_playout.cpp
  frame_playout.h
  live_feed.cpp
  live_feed.h
  device_session_player.cpp
  device_session_player.h
  simulated_patient_player.cpp
  simulated_patient_player.h
)
set_target_properties(armrehab_ui_live PROPERTIES AUTOMOC ON)
target_link_libraries(armrehab_ui_live PUBLIC armrehab_core armrehab_devices Qt6::Core Qt6::Gui)
armrehab_set_warnings(armrehab_ui_live)
