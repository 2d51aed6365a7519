# core/kinematics: the arm model of Table 1 and left/right mirroring.
target_sources(armrehab_core PRIVATE
  arm_model.cpp
  arm_model.h
  arm_side.cpp
  arm_side.h
)
