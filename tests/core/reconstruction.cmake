# Tests of core/reconstruction.
target_sources(core_tests PRIVATE
  reconstruction/arm_solver_test.cpp
  reconstruction/calibration_test.cpp
  reconstruction/ik_integrator_test.cpp
  reconstruction/input_check_test.cpp
  reconstruction/local_fit_test.cpp
  reconstruction/accuracy_eval.cpp
  reconstruction/accuracy_eval.h
  reconstruction/clinic_accuracy_test.cpp
  reconstruction/session_accuracy_test.cpp
  reconstruction/streaming_test.cpp
  reconstruction/live_rom_test.cpp
  reconstruction/online_incremental_test.cpp
)

if(ARMREHAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # core_reconstruction_bench: one closed-form step, one CLIK step, one full
  # step, and a whole simulated 2-minute session read from disk and reconstructed.
  add_executable(core_reconstruction_bench reconstruction/reconstruction_bench.cpp)
  target_link_libraries(core_reconstruction_bench PRIVATE armrehab_core benchmark::benchmark)
  target_include_directories(core_reconstruction_bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/reconstruction")
  target_compile_definitions(core_reconstruction_bench PRIVATE ARMREHAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  armrehab_set_warnings(core_reconstruction_bench)
endif()
