# SPDX-License-Identifier: MIT
# What the package installs besides the programs and the library: the CMake
# package for find_package(odomice), the udev rule, and (with the GUI) the
# desktop entry, its icon and the AppStream metainfo. CPack: cpack.cmake.
include(CMakePackageConfigHelpers)

# --- CMake package: find_package(odomice 1.0) -> odomice::core ---------------
# Relocatable: the config finds itself (PACKAGE_INIT), the targets file uses
# ${_IMPORT_PREFIX}; odomice_core's dependencies are private to the shared
# library (no Eigen / json / libevdev in its headers), so a consumer needs none.
set(ODOMICE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/odomice)
install(EXPORT odomiceTargets NAMESPACE odomice:: DESTINATION ${ODOMICE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/odomiceConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
configure_package_config_file(odomiceConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/odomiceConfig.cmake
  INSTALL_DESTINATION ${ODOMICE_CMAKE_DIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/odomiceConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/odomiceConfigVersion.cmake
  DESTINATION ${ODOMICE_CMAKE_DIR})

# --- udev: the `input` group reads mice (docs/design.md#sources; device_discovery.hpp) ----
# lib/udev/rules.d under the prefix: /usr/lib/udev/rules.d in the package
# (merged /usr, kUdevRuleInstalledPath).
install(FILES 70-odomice.rules DESTINATION lib/udev/rules.d)

# --- licences: the Debian copyright file (DEP-5: MIT, GPL-3.0-or-later for
# ui/ and odomice-gui), where Debian policy wants it. -------------------------
install(FILES debian/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/odomice)

# --- man pages: docs/man/*.1.in with the project version, gzipped -9n as
# Debian wants (no name or time stamp in the header: reproducible) ---------
# Built with the program they describe, so a build of odomice alone can be
# installed and packaged.
function(odomice_man_page program)
  set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${program}.1)
  configure_file(${PROJECT_SOURCE_DIR}/docs/man/${program}.1.in ${page} @ONLY)
  add_custom_command(OUTPUT ${page}.gz
    COMMAND gzip -9nc ${page} > ${page}.gz
    DEPENDS ${page} VERBATIM)
  add_custom_target(${program}_man DEPENDS ${page}.gz)
  add_dependencies(${program} ${program}_man)
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()
odomice_man_page(odomice)
if(ODOMICE_BUILD_GUI)
  odomice_man_page(odomice-gui)
endif()

# --- bash completion of odomice's subcommands and options --------------------
install(FILES bash-completion/odomice DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

# --- desktop integration -------------------------------------------------------
if(ODOMICE_BUILD_GUI)
  install(FILES io.github.odomice.odomice.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES io.github.odomice.odomice.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/odomice.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
