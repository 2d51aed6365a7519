# Google Benchmark executable of devices/ (not in ctest): packets parsed per
# second, robot datagrams per second, pty → sample latency of the driver.
find_package(benchmark REQUIRED)
add_executable(devices_bench devices_bench.cpp)
target_link_libraries(devices_bench PRIVATE armrehab_devices benchmark::benchmark)
armrehab_set_warnings(devices_bench)
