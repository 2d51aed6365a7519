# core/simulation: sources of this module (added to armrehab_core).
target_sources(armrehab_core PRIVATE
  scenario.cpp
  scenario.h
  virtual_patient.cpp
  virtual_patient.h
)
