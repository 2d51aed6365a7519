# core/export: research exports (CSV, OpenSim .mot/.sto/.trc, FHIR R4), docs/exports.md.
target_sources(armrehab_core PRIVATE
  export_data.h
  session_export.cpp
  session_export.h
  opensim_export.cpp
  opensim_export.h
  csv_export.cpp
  csv_export.h
  fhir_export.cpp
  fhir_export.h
  text_file.h
)
