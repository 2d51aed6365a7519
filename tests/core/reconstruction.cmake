# Tests (and benchmarks) of core/reconstruction.
# target_sources(core_tests PRIVATE reconstruction/xxx_test.cpp)
