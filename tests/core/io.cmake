# Tests (and benchmarks) of core/io.
target_sources(core_tests PRIVATE
  io/csv_reader_test.cpp
  io/json_test.cpp
)

if(ARMREHAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # core_io_bench: parsing a 2-minute session's three streams and readSession() (docs/session-io.md).
  add_executable(core_io_bench io/csv_reader_bench.cpp)
  target_link_libraries(core_io_bench PRIVATE armrehab_core benchmark::benchmark)
  target_compile_definitions(core_io_bench PRIVATE ARMREHAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  armrehab_set_warnings(core_io_bench)
endif()
