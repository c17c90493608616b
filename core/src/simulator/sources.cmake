# SPDX-License-Identifier: MIT
# Sources of the simulator area; owned by that area (target_sources on odomice_core).
target_sources(odomice_core PRIVATE
  src/simulator/trajectory.cpp
  src/simulator/fault_plan.cpp
  src/simulator/mouse_stream.cpp
  src/simulator/robot_checks.cpp
  src/simulator/simulated_device.cpp
  src/simulator/simulated_robot_file.cpp
  src/simulator/simulator_source.cpp)

# The built-in robot is resources/mice/default.json, embedded at build time.
set(_odomice_default_mice "${PROJECT_SOURCE_DIR}/resources/mice/default.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_odomice_default_mice}")
file(READ "${_odomice_default_mice}" ODOMICE_DEFAULT_MICE_JSON)
configure_file("${CMAKE_CURRENT_LIST_DIR}/default_robot.cpp.in"
               "${CMAKE_CURRENT_BINARY_DIR}/generated/simulator_default_robot.cpp" @ONLY)
target_sources(odomice_core PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated/simulator_default_robot.cpp")
