# The printed progress report: PDF pages rasterised (pdftoppm, poppler-utils)
# and checked in the layout's chart boxes, its text (pdftotext), the GUI's
# QPrinter path against armrehab-cli, A4/Letter, English/Spanish pages saved
# as screenshots. A 100-session measurement runs by hand (ARMREHAB_BENCH=1).
add_executable(ui_report_tests report_test.cpp report_seed.h)
set_target_properties(ui_report_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_report_tests PRIVATE armrehab_ui_report armrehab_widget_test_support Qt6::Test)
target_compile_definitions(ui_report_tests PRIVATE ARMREHAB_CLI_PATH="$<TARGET_FILE:armrehab-cli>")
add_dependencies(ui_report_tests armrehab-cli)
armrehab_set_warnings(ui_report_tests)
add_test(NAME ui.report COMMAND ui_report_tests)
set_tests_properties(ui.report PROPERTIES ENVIRONMENT "${ARMREHAB_TEST_ENV_OFFSCREEN}" LABELS "widgets")
