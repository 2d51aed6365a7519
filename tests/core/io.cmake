# Tests (and benchmarks) of core/io.
target_sources(core_tests PRIVATE
  io/csv_reader_test.cpp
  io/json_test.cpp
)

if(ARMREHAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # core_io_bench: parsing a 2-minute session's three streams (docs/session-io.md).
  add_executable(core_io_bench io/csv_reader_bench.cpp)
  target_link_libraries(core_io_bench PRIVATE armrehab_core benchmark::benchmark)
  armrehab_set_warnings(core_io_bench)
endif()
