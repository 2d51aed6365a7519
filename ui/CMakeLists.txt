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
  cli/commands_info.cpp
  cli/commands_orient.cpp
  cli/commands_reconstruct.cpp
  cli/commands_simulate.cpp
)
target_link_libraries(armrehab_cli_lib
  PUBLIC armrehab_appenv armrehab_core armrehab_devices armrehab_db Qt6::Core)
armrehab_set_warnings(armrehab_cli_lib)

# The desktop application's widgets.
add_library(armrehab_ui STATIC
  gui_main.cpp
  gui_main.h
  live/live_feed.cpp
  live/live_feed.h
  live/device_session_player.cpp
  live/device_session_player.h
  live/simulated_patient_player.cpp
  live/simulated_patient_player.h
  main_window.cpp
  main_window.h
  view3d/arm_scene.cpp
  view3d/arm_scene.h
  view3d/gl_support.cpp
  view3d/gl_support.h
  view3d/view3d_panel.cpp
  view3d/view3d_panel.h
  view3d/vtk_view_widget.cpp
  view3d/vtk_view_widget.h
)
add_library(ArmRehab::ui ALIAS armrehab_ui)
set_target_properties(armrehab_ui PROPERTIES AUTOMOC ON)
target_link_libraries(armrehab_ui
  PUBLIC armrehab_appenv armrehab_core armrehab_devices armrehab_db
         Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts Qt6::PrintSupport
         # VTK types appear in the view headers (vtkNew members).
         VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingUI
  PRIVATE VTK::CommonDataModel VTK::FiltersSources VTK::FiltersCore VTK::RenderingAnnotation
          VTK::RenderingFreeType VTK::InteractionStyle)
armrehab_set_warnings(armrehab_ui)
# Registers the OpenGL2 render window and the interaction styles with VTK's
# object factories; without it vtkRenderWindow::New() has no implementation.
vtk_module_autoinit(TARGETS armrehab_ui
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)

qt_add_resources(armrehab_ui armrehab_resources
  PREFIX "/"
  BASE "${PROJECT_SOURCE_DIR}/resources"
  FILES "${PROJECT_SOURCE_DIR}/resources/icons/armrehab.svg")

qt_add_translations(armrehab_ui
  TS_FILES
    "${PROJECT_SOURCE_DIR}/translations/armrehab_en.ts"
    "${PROJECT_SOURCE_DIR}/translations/armrehab_es.ts"
  RESOURCE_PREFIX "/i18n"
  LUPDATE_OPTIONS -no-obsolete -locations none)
