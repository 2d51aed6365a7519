# core/reconstruction: the paper's algorithm (closed form, calibration, CLIK) and its pipeline.
target_sources(armrehab_core PRIVATE
  arm_solver.cpp
  arm_solver.h
  calibration.cpp
  calibration.h
  input_check.cpp
  input_check.h
  ik_integrator.cpp
  ik_integrator.h
  local_fit.cpp
  local_fit.h
  session_mirror.cpp
  session_mirror.h
  session_reconstructor.cpp
  session_reconstructor.h
)
