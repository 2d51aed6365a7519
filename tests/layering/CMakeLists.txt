# Layer rules of docs/architecture.md, checked two ways:
#  1. the link interfaces of core/devices/db name no forbidden library;
#  2. a source in a layer that includes a forbidden header fails to compile.

file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/links.cmake" CONTENT
"set(core_links \"$<TARGET_PROPERTY:armrehab_core,LINK_LIBRARIES>;$<TARGET_PROPERTY:armrehab_core,INTERFACE_LINK_LIBRARIES>\")
set(devices_links \"$<TARGET_PROPERTY:armrehab_devices,LINK_LIBRARIES>;$<TARGET_PROPERTY:armrehab_devices,INTERFACE_LINK_LIBRARIES>\")
set(db_links \"$<TARGET_PROPERTY:armrehab_db,LINK_LIBRARIES>;$<TARGET_PROPERTY:armrehab_db,INTERFACE_LINK_LIBRARIES>\")
set(appenv_links \"$<TARGET_PROPERTY:armrehab_appenv,LINK_LIBRARIES>\")
set(cli_links \"$<TARGET_PROPERTY:armrehab_cli_lib,LINK_LIBRARIES>\")
")
add_test(NAME layering.link_interfaces
  COMMAND "${CMAKE_COMMAND}" -DLINKS_FILE=${CMAKE_CURRENT_BINARY_DIR}/links.cmake
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_links.cmake")

# Each probe is one translation unit compiled with exactly the usage
# requirements of one layer; building it must fail on the forbidden include.
function(armrehab_forbidden_include name layer_target source header)
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name} PRIVATE ${layer_target})
  add_test(NAME layering.${name}
    COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${PROJECT_BINARY_DIR} -DTARGET=${name} -DHEADER=${header}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_build_failure.cmake")
  # The probes run `cmake --build` on the shared tree: never two at once.
  set_tests_properties(layering.${name} PROPERTIES RESOURCE_LOCK build_tree TIMEOUT 300)
endfunction()

armrehab_forbidden_include(core_includes_qt armrehab_core core_includes_qt.cpp QObject)
armrehab_forbidden_include(core_includes_vtk armrehab_core core_includes_vtk.cpp vtkObject.h)
armrehab_forbidden_include(core_includes_qtsql armrehab_core core_includes_qtsql.cpp QSqlDatabase)
armrehab_forbidden_include(devices_includes_widgets armrehab_devices devices_includes_widgets.cpp QWidget)
armrehab_forbidden_include(devices_includes_vtk armrehab_devices devices_includes_vtk.cpp vtkObject.h)
armrehab_forbidden_include(db_includes_widgets armrehab_db db_includes_widgets.cpp QWidget)
armrehab_forbidden_include(db_includes_vtk armrehab_db db_includes_vtk.cpp vtkObject.h)
