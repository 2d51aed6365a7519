# core/analysis: movements, ROM, shoulder displacement, compensation events.
target_sources(armrehab_core PRIVATE
  movement_analysis.cpp
  movement_analysis.h
)
target_sources(armrehab_core PRIVATE event_segmentation.cpp event_segmentation.h)
target_sources(armrehab_core PRIVATE streaming_analysis.cpp streaming_analysis.h range_arithmetic.h)
