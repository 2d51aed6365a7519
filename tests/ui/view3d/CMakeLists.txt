# The live 3D view (ui/view3d) on a real X server: pixel checks against poses
# from core's forward kinematics, camera presets, screenshots. Needs only the
# view's library (no database, no devices).
add_executable(ui_view3d_tests view3d_scene_test.cpp)
set_target_properties(ui_view3d_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_view3d_tests PRIVATE armrehab_ui_view3d armrehab_widget_test_support Qt6::Test
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::RenderingCore VTK::RenderingOpenGL2)
armrehab_set_warnings(ui_view3d_tests)
vtk_module_autoinit(TARGETS ui_view3d_tests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
add_test(NAME ui.view3d COMMAND ui_view3d_tests)
set_tests_properties(ui.view3d PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_GL}" LABELS "gl")

# Frames per second of the view while frames stream (a benchmark, not a test):
#   xvfb-run -a -s "-screen 0 1280x1024x24" env LIBGL_ALWAYS_SOFTWARE=1 bin/view3d_bench
if(ARMREHAB_BUILD_BENCHMARKS)
  add_executable(view3d_bench view3d_bench.cpp)
  target_link_libraries(view3d_bench PRIVATE armrehab_ui_view3d Qt6::Widgets VTK::RenderingCore VTK::RenderingAnnotation)
  armrehab_set_warnings(view3d_bench)
  vtk_module_autoinit(TARGETS view3d_bench MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
endif()
