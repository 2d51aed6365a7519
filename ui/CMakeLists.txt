# ui: everything the user sees, plus the command-line front end.
# May use all layers below, Qt Widgets/Charts/OpenGLWidgets/PrintSupport, and VTK.

# Process identity, logs, translations: shared by the GUI and the CLI (Qt Core only,
# so armrehab-cli never loads a GUI library).
add_library(armrehab_appenv STATIC
  app_environment.cpp
  app_environment.h
)
target_link_libraries(armrehab_appenv PUBLIC armrehab_core Qt6::Core)
armrehab_set_warnings(armrehab_appenv)

# The command-line tool's commands (armrehab-cli).
add_library(armrehab_cli_lib STATIC
  cli/cli_app.cpp
  cli/cli_app.h
  cli/command.h
  cli/commands_db.cpp
  cli/commands_devices.cpp
  cli/commands_export.cpp
  cli/commands_info.cpp
  cli/commands_orient.cpp
  cli/commands_reconstruct.cpp
  cli/commands_report.cpp
  cli/commands_simulate.cpp
)
target_link_libraries(armrehab_cli_lib
  PUBLIC armrehab_appenv armrehab_core armrehab_devices armrehab_db Qt6::Core Qt6::Gui)
# The progress report (ui/report; Qt Gui only, no Widgets).
target_link_libraries(armrehab_cli_lib PRIVATE armrehab_ui_report_render)
armrehab_set_warnings(armrehab_cli_lib)

# Icons and translations, linked by the window and by every feature's tests
# (Spanish screenshots). lupdate scans every source under ui/ (all features).
add_library(armrehab_ui_resources STATIC resources_anchor.cpp)
target_link_libraries(armrehab_ui_resources PUBLIC Qt6::Core)
armrehab_set_warnings(armrehab_ui_resources)
qt_add_resources(armrehab_ui_resources armrehab_resources
  PREFIX "/"
  BASE "${PROJECT_SOURCE_DIR}/resources"
  FILES "${PROJECT_SOURCE_DIR}/resources/icons/armrehab.svg"
        "${PROJECT_SOURCE_DIR}/resources/placement/shoulder_sensor.svg"
        "${PROJECT_SOURCE_DIR}/resources/placement/upper_arm_sensor.svg")
file(GLOB_RECURSE ARMREHAB_UI_TR_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
qt_add_translations(armrehab_ui_resources
  TS_FILES
    "${PROJECT_SOURCE_DIR}/translations/armrehab_en.ts"
    "${PROJECT_SOURCE_DIR}/translations/armrehab_es.ts"
  SOURCES ${ARMREHAB_UI_TR_SOURCES}
  # Headers resolve from the repository root, so lupdate sees each class's
  # namespace (the context tr() uses at run time).
  INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}"
  RESOURCE_PREFIX "/i18n"
  LUPDATE_OPTIONS -no-obsolete -locations none)

# The desktop application's widgets: one static library per feature folder
# (ui/<feature>/CMakeLists.txt defines armrehab_ui_<feature>), so a feature and
# its tests build without the rest of the window. armrehab_ui is the window that
# puts them together.
# Order matters: a feature links the ones before it (session uses game,
# export and calibration).
set(ARMREHAB_UI_FEATURES view3d live accounts patients settings game plots alerts
    calibration report history export session
  CACHE INTERNAL "ui feature folders, each a library armrehab_ui_<feature>")
foreach(feature IN LISTS ARMREHAB_UI_FEATURES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${feature}/CMakeLists.txt")
    add_subdirectory(${feature})
  endif()
endforeach()

add_library(armrehab_ui STATIC
  gui_main.cpp
  gui_main.h
  main_window.cpp
  main_window.h
)
add_library(ArmRehab::ui ALIAS armrehab_ui)
set_target_properties(armrehab_ui PROPERTIES AUTOMOC ON)
target_link_libraries(armrehab_ui
  PUBLIC armrehab_appenv armrehab_core armrehab_devices armrehab_db
         Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts Qt6::PrintSupport)
foreach(feature IN LISTS ARMREHAB_UI_FEATURES)
  if(TARGET armrehab_ui_${feature})
    target_link_libraries(armrehab_ui PUBLIC armrehab_ui_${feature})
  endif()
endforeach()
armrehab_set_warnings(armrehab_ui)
target_link_libraries(armrehab_ui PUBLIC armrehab_ui_resources)

