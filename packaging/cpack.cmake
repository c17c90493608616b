# SPDX-License-Identifier: MIT
# One Debian package with everything: `cpack -G DEB` in the build directory
# (or `cmake --build BUILD --target package`) writes odomice_VERSION_ARCH.deb.
# Included from the top-level CMakeLists.txt, after every install() rule.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME odomice)
# The one version: project() in CMakeLists.txt, also `odomice --version`.
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "odomice")
set(CPACK_PACKAGE_CONTACT "odomice maintainers <odomice@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Dead-reckoning odometry from several optical mice")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "odomice turns several USB optical mice mounted under a mobile robot into an\n"
    "odometer: guided calibration, live tracking with per-mouse health, replay of\n"
    "libinput recordings, a simulator, and a C++ runtime library for the robot.\n"
    "Contains odomice (CLI), odomice-gui, libodomice_core with its headers and\n"
    "CMake package, and a udev rule giving the input group access to mice.")
# MIT and GPL-3.0-or-later: LICENSE explains the split; the package carries
# packaging/debian/copyright (packaging/CMakeLists.txt).
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # odomice_1.0.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Debug info stays in the build tree (RelWithDebInfo binaries are ~5x larger).
set(CPACK_STRIP_FILES ON)
# Run-time dependencies from the binaries' ELF NEEDED entries (dpkg-shlibdeps),
# so `apt install ./odomice_*.deb` pulls in Qt, QCustomPlot, libevdev, libudev.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Our own libodomice_core.so.1 is in the package: an shlibs file for it, and
# the ldconfig trigger.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_BINARY_DIR}/core)
# The window icon is an SVG: Qt's SVG image plugin draws it.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libqt6svg6")
# The udev rule takes effect without a reboot (postinst / postrm); ldconfig
# learns libodomice_core.so.1 (triggers).
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/packaging/debian/postinst ${PROJECT_SOURCE_DIR}/packaging/debian/postrm
    ${PROJECT_SOURCE_DIR}/packaging/debian/triggers)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
