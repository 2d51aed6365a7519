# Fails when a lower layer links a library it must never use.
include("${LINKS_FILE}")
function(forbid layer links pattern)
  foreach(lib IN LISTS links)
    if(lib MATCHES "${pattern}")
      message(FATAL_ERROR "layer ${layer} links forbidden library '${lib}' (pattern ${pattern})")
    endif()
  endforeach()
  message(STATUS "${layer}: ${links} — ok")
endfunction()
forbid(core "${core_links}" "Qt|VTK|vtk|[Ss]ql|armrehab_(devices|db|ui)")
forbid(devices "${devices_links}" "Widgets|Gui|OpenGL|Charts|VTK|vtk|Sql|armrehab_(db|ui)")
forbid(db "${db_links}" "Widgets|Gui|OpenGL|Charts|VTK|vtk|armrehab_(devices|ui)")
forbid(appenv "${appenv_links}" "Widgets|Gui|VTK|vtk")
# The CLI may paint (Qt Gui: the PDF report on QPdfWriter, offscreen) but
# never loads widgets, OpenGL, charts, VTK or the window's libraries; the
# report's renderer and the export logic are Gui/Core-only feature libraries.
forbid(cli "${cli_links}" "Widgets|OpenGL|Charts|PrintSupport|VTK|vtk|armrehab_ui($|_(accounts|alerts|calibration|game|history|live|patients|plots|session|settings|view3d|report)$)")
