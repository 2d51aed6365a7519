# db: everything a clinic keeps. May use core and Qt Sql — never Widgets or VTK.
add_library(armrehab_db STATIC
  audit.cpp
  audit.h
  database.cpp
  database.h
  history_queries.cpp
  history_queries.h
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
  sensor_store.cpp
  sensor_store.h
  session_import.cpp
  session_import.h
  users.cpp
  users.h
)
add_library(ArmRehab::db ALIAS armrehab_db)
set_target_properties(armrehab_db PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(armrehab_db PUBLIC armrehab_core Qt6::Core Qt6::Sql)
# Password hashing (Argon2id, HMAC-SHA256): libsodium, found through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET GLOBAL libsodium)
target_link_libraries(armrehab_db PRIVATE PkgConfig::SODIUM)
armrehab_set_warnings(armrehab_db)
