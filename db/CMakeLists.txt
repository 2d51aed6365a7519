# db: everything a clinic keeps. May use core and Qt Sql — never Widgets or VTK.
add_library(armrehab_db STATIC
  audit.cpp
  audit.h
  database.cpp
  database.h
  models.cpp
  models.h
  password_hash.cpp
  password_hash.h
  repository.cpp
  repository.h
  results.cpp
  results.h
  schema.cpp
  schema.h
  session_import.cpp
  session_import.h
  users.cpp
  users.h
)
add_library(ArmRehab::db ALIAS armrehab_db)
set_target_properties(armrehab_db PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(armrehab_db PUBLIC armrehab_core Qt6::Core Qt6::Sql)
armrehab_set_warnings(armrehab_db)
