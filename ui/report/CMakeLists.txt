# The printed progress report (issue 14).
# - armrehab_ui_report_render: the pages, painted with QPainter on any
#   QPagedPaintDevice (Qt Gui only: armrehab-cli links it without Widgets).
# - armrehab_ui_report: print preview, printing and PDF export with QPrinter.
add_library(armrehab_ui_report_render STATIC
  report_renderer.cpp
  report_renderer.h
)
target_link_libraries(armrehab_ui_report_render
  PUBLIC armrehab_ui_history_logic armrehab_ui_resources Qt6::Gui)
armrehab_set_warnings(armrehab_ui_report_render)

add_library(armrehab_ui_report STATIC
  report_printing.cpp
  report_printing.h
)
target_link_libraries(armrehab_ui_report
  PUBLIC armrehab_ui_report_render Qt6::Widgets Qt6::PrintSupport)
armrehab_set_warnings(armrehab_ui_report)
