# Tests (and benchmarks) of core/simulation.
# target_sources(core_tests PRIVATE simulation/xxx_test.cpp)
