# Tests (and benchmarks) of core/simulation.
target_sources(core_tests PRIVATE
  simulation/virtual_patient_test.cpp
)
