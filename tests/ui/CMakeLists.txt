# ui tests: QtTest for widgets (offscreen) and the VTK view (real X server).

# Entry point that installs the OpenGL default format before QApplication,
# exactly as the application does.
add_library(armrehab_qtest_main STATIC qtest_main.cpp qtest_main.h)
target_link_libraries(armrehab_qtest_main PUBLIC armrehab_ui Qt6::Test)

# Support for every feature's widget tests (offscreen main, screenshots,
# language), then one folder of tests per ui/<feature>.
add_library(armrehab_widget_test_support STATIC
  common/widget_test_support.cpp common/widget_test_support.h)
target_include_directories(armrehab_widget_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/common")
target_link_libraries(armrehab_widget_test_support
  PUBLIC armrehab_appenv armrehab_ui_resources Qt6::Widgets Qt6::Test)
target_compile_definitions(armrehab_widget_test_support
  PRIVATE ARMREHAB_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
armrehab_set_warnings(armrehab_widget_test_support)
foreach(feature IN LISTS ARMREHAB_UI_FEATURES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${feature}/CMakeLists.txt")
    add_subdirectory(${feature})
  endif()
endforeach()
add_subdirectory(bench)

add_executable(ui_main_window_offscreen_tests main_window_offscreen_test.cpp)
set_target_properties(ui_main_window_offscreen_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_main_window_offscreen_tests PRIVATE armrehab_qtest_main)
armrehab_set_warnings(ui_main_window_offscreen_tests)
add_test(NAME ui.main_window_offscreen COMMAND ui_main_window_offscreen_tests)
set_tests_properties(ui.main_window_offscreen PROPERTIES
  ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")

# A therapist's day end to end (offscreen): accounts, patient, a session of
# two trials on the virtual patient, results in the database and on screen.
add_executable(ui_workstation_tests workstation_test.cpp)
set_target_properties(ui_workstation_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_workstation_tests PRIVATE armrehab_qtest_main armrehab_widget_test_support)
armrehab_set_warnings(ui_workstation_tests)
add_test(NAME ui.workstation COMMAND ui_workstation_tests)
set_tests_properties(ui.workstation PROPERTIES
  ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")

add_executable(ui_vtk_render_tests vtk_render_test.cpp)
set_target_properties(ui_vtk_render_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_vtk_render_tests PRIVATE armrehab_qtest_main
  VTK::CommonCore VTK::RenderingCore VTK::FiltersSources VTK::RenderingOpenGL2)
armrehab_set_warnings(ui_vtk_render_tests)
vtk_module_autoinit(TARGETS ui_vtk_render_tests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
add_test(NAME ui.vtk_render COMMAND ui_vtk_render_tests)
set_tests_properties(ui.vtk_render PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_GL}" LABELS "gl")

# The two executables as a user runs them (exit codes, help, headless start).
add_executable(app_process_tests app_process_test.cpp)
target_link_libraries(app_process_tests PRIVATE armrehab_qt_gtest_main Qt6::Core)
target_compile_definitions(app_process_tests PRIVATE
  ARMREHAB_CLI_PATH="$<TARGET_FILE:armrehab-cli>"
  ARMREHAB_GUI_PATH="$<TARGET_FILE:armrehab>")
add_dependencies(app_process_tests armrehab armrehab-cli)
armrehab_set_warnings(app_process_tests)
gtest_discover_tests(app_process_tests DISCOVERY_TIMEOUT 60)

# Every source string of the user interface has a Spanish translation: lupdate
# on the current sources into a copy of the .ts in the build tree (never the
# committed file), then no unfinished, new or empty translation.
add_test(NAME ui.translations_complete
  COMMAND "${CMAKE_COMMAND}" "-DLUPDATE=$<TARGET_FILE:Qt6::lupdate>"
          -DTS_FILE=${PROJECT_SOURCE_DIR}/translations/armrehab_es.ts
          -DUI_DIR=${PROJECT_SOURCE_DIR}/ui -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/translations_check
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_translations.cmake")
