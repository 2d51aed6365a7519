# The live 3D view: a Qt 6 QOpenGLWidget hosting VTK (docs/architecture.md).
# Needs only core (ArmFrame is header-only in ui/live/), Qt and VTK.
add_library(armrehab_ui_view3d STATIC
  arm_scene.cpp
  arm_scene.h
  gl_support.cpp
  gl_support.h
  view3d_panel.cpp
  view3d_panel.h
  vtk_view_widget.cpp
  vtk_view_widget.h
)
set_target_properties(armrehab_ui_view3d PROPERTIES AUTOMOC ON)
target_include_directories(armrehab_ui_view3d PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(armrehab_ui_view3d
  PUBLIC armrehab_core
         Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
         # VTK types appear in the view headers (vtkNew members).
         VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingUI
  PRIVATE VTK::CommonDataModel VTK::CommonMath VTK::FiltersSources VTK::FiltersCore
          VTK::RenderingAnnotation VTK::RenderingFreeType VTK::InteractionStyle)
armrehab_set_warnings(armrehab_ui_view3d)
# Registers the OpenGL2 render window and the interaction styles with VTK's
# object factories; without it vtkRenderWindow::New() has no implementation.
vtk_module_autoinit(TARGETS armrehab_ui_view3d
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
