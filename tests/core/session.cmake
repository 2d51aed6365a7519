# Tests (and benchmarks) of core/session.
target_sources(core_tests PRIVATE
  session/session_io_test.cpp
)
target_sources(core_tests PRIVATE session/session_events_test.cpp)
target_sources(core_tests PRIVATE session/meta_conventions_test.cpp)
