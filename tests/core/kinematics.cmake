# Tests of core/kinematics.
target_sources(core_tests PRIVATE
  kinematics/arm_model_test.cpp
  kinematics/arm_side_test.cpp
)
