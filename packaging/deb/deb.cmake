# Debian-specific CPack settings and the files only the package needs.
# The package is checked by scripts/test.d/post-package.sh (lintian,
# desktop-file-validate, appstreamcli, then installed and run).
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
# The synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY; CPack indents each line.
set(CPACK_PACKAGE_DESCRIPTION "ArmRehab is a clinician-facing desktop application for robot-aided
upper-limb rehabilitation after stroke. From an end-effector robot's handle
pose, an accelerometer on the upper arm and a MARG sensor on the shoulder
(two Shimmer3 units) it reconstructs the whole arm live: five joint angles
and the shoulder's position and orientation.
.
The package holds the workstation (armrehab), the batch tool (armrehab-cli)
and the Shimmer3 and robot emulators used for training and testing.")
# Library dependencies (Qt 6, VTK 9.1, ...) computed from the binaries.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The SQL drivers and the SVG icon engine are plugins: no binary links them.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite, libqt6svg6")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "bluez, libqt6sql6-psql")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)

set(_deb "${CMAKE_CURRENT_LIST_DIR}")
set(_gen "${PROJECT_BINARY_DIR}/packaging")
install(FILES "${_deb}/org.armrehab.ArmRehab.desktop" DESTINATION share/applications)
configure_file("${_deb}/org.armrehab.ArmRehab.metainfo.xml" "${_gen}/org.armrehab.ArmRehab.metainfo.xml" @ONLY)
install(FILES "${_gen}/org.armrehab.ArmRehab.metainfo.xml" DESTINATION share/metainfo)
install(FILES "${PROJECT_SOURCE_DIR}/resources/icons/armrehab.svg"
        DESTINATION share/icons/hicolor/scalable/apps)
install(FILES "${_deb}/copyright" DESTINATION share/doc/armrehab)
# Debian wants the changelog and man pages compressed, reproducibly (-n: no
# time stamp in the gzip header).
find_program(ARMREHAB_GZIP gzip REQUIRED)
foreach(_pair "changelog|changelog.gz" "armrehab.1|armrehab.1.gz"
              "armrehab-shimmer-emu.1|armrehab-shimmer-emu.1.gz" "armrehab-robot-sim.1|armrehab-robot-sim.1.gz")
  string(REPLACE "|" ";" _pair "${_pair}")
  list(GET _pair 0 _in)
  list(GET _pair 1 _out)
  add_custom_command(OUTPUT "${_gen}/${_out}"
    COMMAND "${ARMREHAB_GZIP}" -9n -c "${_deb}/${_in}" > "${_gen}/${_out}"
    DEPENDS "${_deb}/${_in}" VERBATIM)
  list(APPEND _gzipped "${_gen}/${_out}")
endforeach()
# armrehab-cli's man page and bash completion come from its own option tables
# (the same ones its --help prints), generated at build time.
add_custom_command(OUTPUT "${_gen}/armrehab-cli.1.gz"
  COMMAND sh -c "\"$1\" man | \"$2\" -9n > \"$3\"" sh "$<TARGET_FILE:armrehab-cli>" "${ARMREHAB_GZIP}"
          "${_gen}/armrehab-cli.1.gz"
  DEPENDS armrehab-cli VERBATIM)
add_custom_command(OUTPUT "${_gen}/armrehab-cli.bash"
  COMMAND sh -c "\"$1\" completion bash > \"$2\"" sh "$<TARGET_FILE:armrehab-cli>" "${_gen}/armrehab-cli.bash"
  DEPENDS armrehab-cli VERBATIM)
list(APPEND _gzipped "${_gen}/armrehab-cli.1.gz" "${_gen}/armrehab-cli.bash")
add_custom_target(armrehab_package_docs ALL DEPENDS ${_gzipped})
install(FILES "${_gen}/armrehab-cli.1.gz" DESTINATION share/man/man1)
install(FILES "${_gen}/armrehab-cli.bash" DESTINATION share/bash-completion/completions RENAME armrehab-cli)
install(FILES "${_gen}/changelog.gz" DESTINATION share/doc/armrehab)
install(FILES "${_gen}/armrehab.1.gz" "${_gen}/armrehab-shimmer-emu.1.gz" "${_gen}/armrehab-robot-sim.1.gz"
        DESTINATION share/man/man1)
# The emulators stand in for the hardware in training and support.
install(TARGETS armrehab-shimmer-emu armrehab-robot-sim RUNTIME DESTINATION bin)
