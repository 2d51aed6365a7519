# Debian-specific CPack settings.
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Library dependencies (Qt 6, VTK 9.1, ...) computed from the binaries.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "bluez, libqt6sql6-sqlite, libqt6sql6-psql")
install(FILES "${CMAKE_CURRENT_LIST_DIR}/armrehab.desktop" DESTINATION share/applications)
install(FILES "${PROJECT_SOURCE_DIR}/resources/icons/armrehab.svg"
        DESTINATION share/icons/hicolor/scalable/apps)
