# One test executable per library; see docs/testing.md.
find_package(GTest REQUIRED)
include(GoogleTest)

# Environment for tests that use Qt widgets without OpenGL, and for those that
# need a real X server (scripts/test.sh runs ctest under xvfb-run).
set(ARMREHAB_TEST_ENV_OFFSCREEN "QT_QPA_PLATFORM=offscreen")
set(ARMREHAB_TEST_ENV_GL "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")

# The read-only materials beside the repository (shared/: paper, specs, BROAD
# recordings). CI lays a copy next to the clone, so the relative path holds.
get_filename_component(ARMREHAB_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
set(ARMREHAB_SHARED_DIR "${ARMREHAB_SHARED_DIR}" CACHE PATH "Folder with the shared materials")

# gtest main that owns a QCoreApplication (Qt SQL and Qt networking need one).
add_library(armrehab_qt_gtest_main STATIC common/qt_gtest_main.cpp)
target_link_libraries(armrehab_qt_gtest_main PUBLIC GTest::gtest Qt6::Core)

add_subdirectory(core)
add_subdirectory(devices)
add_subdirectory(db)
add_subdirectory(ui)
add_subdirectory(layering)
add_subdirectory(cli)
