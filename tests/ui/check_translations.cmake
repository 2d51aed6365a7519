# ui.translations_complete: every user-visible string of the UI has a Spanish
# translation — including strings added to the sources since the .ts file was
# last regenerated. lupdate runs here, on the current sources, into a private
# copy of the committed .ts (WORK_DIR), exactly as the update_translations
# target would (-no-obsolete -locations none, includes from the repository
# root); the committed file in the source tree is never written (checked).
# Fails on any unfinished, new or empty translation, naming the first ones.
#   cmake -DLUPDATE=... -DTS_FILE=translations/armrehab_es.ts -DUI_DIR=ui
#         -DINCLUDE_DIR=<repo root> -DWORK_DIR=<build dir> -P check_translations.cmake
foreach(var LUPDATE TS_FILE UI_DIR INCLUDE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_translations.cmake: expected -D${var}=..., got nothing")
  endif()
endforeach()
if(NOT EXISTS "${TS_FILE}")
  message(FATAL_ERROR "expected the translation file ${TS_FILE}, got no such file")
endif()
file(SHA256 "${TS_FILE}" committed_hash)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
get_filename_component(ts_name "${TS_FILE}" NAME)
set(copy "${WORK_DIR}/${ts_name}")
file(COPY_FILE "${TS_FILE}" "${copy}")

file(GLOB_RECURSE sources "${UI_DIR}/*.cpp" "${UI_DIR}/*.h")
list(SORT sources)
list(JOIN sources "\n" source_lines)
file(WRITE "${WORK_DIR}/sources.lst" "${source_lines}\n")
execute_process(
  COMMAND "${LUPDATE}" -no-obsolete -locations none -I "${INCLUDE_DIR}" "@${WORK_DIR}/sources.lst" -ts "${copy}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lupdate failed (exit ${rc}):\n${out}\n${err}")
endif()
file(SHA256 "${TS_FILE}" after_hash)
if(NOT committed_hash STREQUAL after_hash)
  message(FATAL_ERROR "${TS_FILE} changed while checking: the check must only write its copy in ${WORK_DIR}")
endif()

file(READ "${copy}" ts)
# CMake lists split on ';': keep source texts that contain one in one piece.
string(REPLACE ";" "," ts "${ts}")
string(REGEX MATCHALL "<message>" messages "${ts}")
list(LENGTH messages count)
if(count EQUAL 0)
  message(FATAL_ERROR "${copy}: expected the UI's messages, got none (lupdate output:\n${out})")
endif()
# Each message whose translation is unfinished (new strings come in as unfinished) or empty.
string(REGEX MATCHALL
  "<source>[^<]*</source>[ \t\r\n]*(<oldsource>[^<]*</oldsource>[ \t\r\n]*)?(<comment>[^<]*</comment>[ \t\r\n]*)?(<extracomment>[^<]*</extracomment>[ \t\r\n]*)?<translation( type=\"unfinished\"[^>]*>|>[ \t\r\n]*</translation>)"
  bad "${ts}")
list(LENGTH bad nbad)
if(nbad GREATER 0)
  set(listed "")
  set(i 0)
  foreach(m IN LISTS bad)
    if(i LESS 15)
      string(REGEX REPLACE "^<source>([^<]*)</source>.*" "\\1" src "${m}")
      string(APPEND listed "\n  \"${src}\"")
    endif()
    math(EXPR i "${i} + 1")
  endforeach()
  message(FATAL_ERROR
    "${ts_name}: expected every UI string translated, got ${nbad} of ${count} unfinished or new "
    "(lupdate on the current sources; translations go to /work/notes/tr-<name>.tsv and the "
    "coordinator regenerates the .ts). First ones:${listed}")
endif()
message(STATUS "${ts_name}: ${count} messages from the current sources, all translated")
