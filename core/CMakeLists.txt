# SPDX-License-Identifier: MIT
# odomice_core: the Qt-free library the CLI, the GUI and a robot's runtime link.
add_library(odomice_core SHARED)
add_library(odomice::core ALIAS odomice_core)
set_target_properties(odomice_core PROPERTIES
  EXPORT_NAME core
  OUTPUT_NAME odomice_core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  POSITION_INDEPENDENT_CODE ON)
target_compile_features(odomice_core PUBLIC cxx_std_20)
target_include_directories(odomice_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(odomice_core
  PRIVATE odomice_warnings Eigen3::Eigen nlohmann_json::nlohmann_json
          PkgConfig::LIBEVDEV PkgConfig::LIBUDEV)

target_sources(odomice_core PRIVATE
  src/base/error.cpp
  src/base/log.cpp
  src/base/frame.cpp
  src/base/pose.cpp
  src/base/mouse_model.cpp
  src/base/calibration_file.cpp
  src/base/atomic_file.cpp
  src/base/pose_csv.cpp
  src/base/paced_reader.cpp)

# Each area lists its own sources, so parallel work does not collide here.
include(src/estimator/sources.cmake)
include(src/simulator/sources.cmake)
include(src/recording/sources.cmake)
include(src/live/sources.cmake)
include(src/calibration/sources.cmake)
include(src/runtime/sources.cmake)
include(src/interop/sources.cmake)

install(TARGETS odomice_core EXPORT odomiceTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/odomice DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
