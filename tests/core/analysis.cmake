# Tests of core/analysis.
target_sources(core_tests PRIVATE
  analysis/movement_analysis_test.cpp
)
target_sources(core_tests PRIVATE analysis/event_segmentation_test.cpp)
target_sources(core_tests PRIVATE analysis/streaming_analysis_test.cpp)
