# The whole workstation under load (a benchmark run by hand under Xvfb, not a
# test): 3D frame rate, event-loop stalls, arrival-to-screen delay, CPU use.
#   xvfb-run -a -s "-screen 0 1920x1080x24" env LIBGL_ALWAYS_SOFTWARE=1 bin/workstation_bench
if(ARMREHAB_BUILD_BENCHMARKS)
  add_executable(workstation_bench workstation_bench.cpp)
  target_link_libraries(workstation_bench PRIVATE armrehab_ui Qt6::Widgets Qt6::OpenGLWidgets VTK::RenderingCore)
  armrehab_set_warnings(workstation_bench)
  vtk_module_autoinit(TARGETS workstation_bench MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
endif()
