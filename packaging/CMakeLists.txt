# CPack: a Debian package of the application and the command-line tool.
# `cpack --config build/release/CPackConfig.cmake` (or `cmake --build build/release --target package`).
set(CPACK_PACKAGE_NAME "armrehab")
set(CPACK_PACKAGE_VENDOR "ArmRehab")
set(CPACK_PACKAGE_CONTACT "ArmRehab maintainers <maintainers@armrehab.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_RESOURCE_FILE_README "${PROJECT_SOURCE_DIR}/README.md")
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
include("${CMAKE_CURRENT_SOURCE_DIR}/deb/deb.cmake")
include(CPack)
