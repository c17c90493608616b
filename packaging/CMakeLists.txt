# Packaging (udev rule, .desktop, AppStream, CPack, CMake package): see the
# packaging issue. For now: the exported CMake package for odomice::core.
include(CMakePackageConfigHelpers)
install(EXPORT odomiceTargets NAMESPACE odomice:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/odomice)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/odomiceConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
configure_package_config_file(odomiceConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/odomiceConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/odomice)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/odomiceConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/odomiceConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/odomice)
