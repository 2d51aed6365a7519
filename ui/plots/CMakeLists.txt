# Live plots (Qt Charts): joint angles, ROM so far against the previous
# session, shoulder displacement against the alert levels. The logic
# (LivePlotModel) needs Qt Core only; the charts show it.
add_library(armrehab_ui_plots STATIC
  joint_labels.cpp
  joint_labels.h
  live_plot_model.cpp
  live_plot_model.h
  live_plots_widget.cpp
  live_plots_widget.h
  previous_rom.cpp
  previous_rom.h
  ring_buffer.h
)
set_target_properties(armrehab_ui_plots PROPERTIES AUTOMOC ON)
target_include_directories(armrehab_ui_plots PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(armrehab_ui_plots
  PUBLIC armrehab_core armrehab_db Qt6::Core Qt6::Widgets Qt6::Charts)
armrehab_set_warnings(armrehab_ui_plots)
