# core/orientation: sources of this module (added to armrehab_core).
target_sources(armrehab_core PRIVATE
  marg_calibration.cpp
  marg_calibration.h
  marg_common.cpp
  marg_common.h
  madgwick_filter.cpp
  madgwick_filter.h
  orientation_error.cpp
  orientation_error.h
  shoulder_marg_filter.cpp
  shoulder_marg_filter.h
)
