# Tests (and benchmarks) of core/orientation.
target_sources(core_tests PRIVATE
  orientation/broad_data.cpp
  orientation/broad_data.h
  orientation/synthetic_marg.cpp
  orientation/synthetic_marg.h
  orientation/orientation_error_test.cpp
  orientation/madgwick_filter_test.cpp
  orientation/shoulder_marg_filter_test.cpp
  orientation/marg_calibration_test.cpp
)

if(ARMREHAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # core_orientation_bench: one update of each MARG filter on BROAD-like data.
  add_executable(core_orientation_bench
    orientation/orientation_bench.cpp
    orientation/broad_data.cpp)
  target_link_libraries(core_orientation_bench PRIVATE armrehab_core benchmark::benchmark)
  target_compile_definitions(core_orientation_bench PRIVATE ARMREHAB_SHARED_DIR="${ARMREHAB_SHARED_DIR}")
  armrehab_set_warnings(core_orientation_bench)
endif()
