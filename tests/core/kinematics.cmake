# Tests (and benchmarks) of core/kinematics.
# target_sources(core_tests PRIVATE kinematics/xxx_test.cpp)
