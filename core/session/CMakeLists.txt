# core/session: sources of this module (added to armrehab_core).
target_sources(armrehab_core PRIVATE
  session_data.h
  session_io.cpp
  session_io.h
)
target_sources(armrehab_core PRIVATE session_events.cpp session_events.h)
