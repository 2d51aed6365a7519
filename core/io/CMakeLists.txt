# core/io: sources of this module (added to armrehab_core).
target_sources(armrehab_core PRIVATE
  csv_reader.cpp
  csv_reader.h
  csv_writer.cpp
  csv_writer.h
  json.cpp
  json.h
)
