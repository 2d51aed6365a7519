# Tests (and benchmarks) of core/orientation.
# target_sources(core_tests PRIVATE orientation/xxx_test.cpp)
