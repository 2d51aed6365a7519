# Tests of core/export (research exports).
target_sources(core_tests PRIVATE
  export/export_test_support.h
  export/opensim_export_test.cpp
  export/csv_fhir_export_test.cpp
  export/export_bench_test.cpp
)
