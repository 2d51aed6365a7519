# Tests (and benchmarks) of core/session.
# target_sources(core_tests PRIVATE session/xxx_test.cpp)
