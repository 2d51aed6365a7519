# Tests (and benchmarks) of core/io.
# target_sources(core_tests PRIVATE io/xxx_test.cpp)
