# db: everything a clinic keeps. May use core and Qt Sql — never Widgets or VTK.
add_library(armrehab_db STATIC
  database.cpp
  database.h
)
add_library(ArmRehab::db ALIAS armrehab_db)
set_target_properties(armrehab_db PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(armrehab_db PUBLIC armrehab_core Qt6::Core Qt6::Sql)
armrehab_set_warnings(armrehab_db)
