# Tests of core/reconstruction.
target_sources(core_tests PRIVATE
  reconstruction/arm_solver_test.cpp
  reconstruction/calibration_test.cpp
  reconstruction/ik_integrator_test.cpp
  reconstruction/local_fit_test.cpp
)
