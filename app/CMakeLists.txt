# app: thin mains only. All logic lives in ui/ (and below).
add_executable(armrehab main.cpp)
target_link_libraries(armrehab PRIVATE armrehab_ui)
armrehab_set_warnings(armrehab)

add_executable(armrehab-cli cli_main.cpp)
target_link_libraries(armrehab-cli PRIVATE armrehab_cli_lib)
armrehab_set_warnings(armrehab-cli)

install(TARGETS armrehab armrehab-cli RUNTIME DESTINATION bin)
