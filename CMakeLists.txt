# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(odomice VERSION 1.0.0 LANGUAGES C CXX
        DESCRIPTION "Dead-reckoning odometry from several optical mice")

include(GNUInstallDirs)
include(FeatureSummary)

option(ODOMICE_BUILD_GUI "Build odomice-gui and the ui library (needs Qt 6 Widgets + QCustomPlot)" ON)
option(ODOMICE_BUILD_TESTS "Build the Qt Test suites" ON)
option(ODOMICE_BUILD_BENCHMARKS "Build the benchmarks (label bench, not run in CI)" ON)
# Precompiled Qt / QCustomPlot / CLI11 headers: parsing them was most of a
# cold build (and CI always starts cold): a ui file 13.8 -> 5.4 s of CPU.
option(ODOMICE_PCH "Precompile the heavy third-party headers" ON)
# Unity build of our libraries and programs (CMake batches of 8 sources): the
# headers (Eigen, nlohmann, Qt) and the inline code they instantiate are
# compiled once per batch instead of once per file. The cli, gui and
# packaging targets of CI: 417 s of CPU instead of ~900 s. Turn it off for
# quick incremental rebuilds of one file. The tests are single-source and
# keep their own files (tests/CMakeLists.txt).
option(ODOMICE_UNITY_BUILD "Compile each library's sources in batches (a cold build in about half the CPU time)" ON)
if(ODOMICE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Warnings are a property of our own targets, not a global flag.
add_library(odomice_warnings INTERFACE)
target_compile_options(odomice_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(ODOMICE_UNITY_BUILD)
  # GCC takes a source file included by a unity file for a header, and then
  # flags every pimpl `struct X::Impl` holding a type from that file's
  # anonymous namespace, which is correct in a .cpp of its own.
  target_compile_options(odomice_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Wno-subobject-linkage>)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEVDEV REQUIRED IMPORTED_TARGET libevdev)
pkg_check_modules(LIBUDEV REQUIRED IMPORTED_TARGET libudev)
# MCAP chunk compression (core/src/interop); also the MCAP test decompresses with it.
pkg_check_modules(LIBZSTD REQUIRED IMPORTED_TARGET libzstd)

add_subdirectory(core)
add_subdirectory(remote)  # odomice serve: Foxglove WebSocket server (websocketpp)

find_package(CLI11 2.1 REQUIRED)
add_subdirectory(app/cli)

if(ODOMICE_BUILD_GUI OR ODOMICE_BUILD_TESTS)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core)
endif()
if(ODOMICE_BUILD_GUI)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Gui Widgets PrintSupport)
  find_package(QCustomPlotQt6 REQUIRED)
  add_subdirectory(ui)
  add_subdirectory(app/gui)
endif()

if(ODOMICE_BUILD_TESTS)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Test)
  enable_testing()
  add_subdirectory(tests)
endif()

add_subdirectory(packaging)
include(packaging/cpack.cmake)  # last: after every install() rule

feature_summary(WHAT ALL FATAL_ON_MISSING_REQUIRED_PACKAGES)
