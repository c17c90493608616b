# SPDX-License-Identifier: MIT
add_executable(odomice
  main.cpp
  command_line.cpp
  cli_support.cpp
  recording_summary.cpp
  cmd_simulate.cpp
  fault_report.cpp
  cmd_info.cpp
  cmd_track.cpp
  cmd_calibrate.cpp
  cmd_export.cpp
  cmd_devices.cpp
  cmd_record.cpp
  cmd_udev_rule.cpp
  cmd_serve.cpp
  live_cli.cpp
  track_sinks.cpp)
target_link_libraries(odomice PRIVATE odomice::core odomice::remote odomice_warnings CLI11::CLI11
                                      nlohmann_json::nlohmann_json)
# No precompiled header: CLI11 is only in command_line.cpp (commands.hpp says
# why), nlohmann only in two commands; a shared header would put CLI11's
# namespace-scope validator objects, built in every file, back into all.
# The project version (CMakeLists.txt, also the .deb's): `odomice --version`
# and the server's metadata.
set_source_files_properties(cmd_serve.cpp command_line.cpp PROPERTIES
  COMPILE_DEFINITIONS ODOMICE_VERSION="${PROJECT_VERSION}")
install(TARGETS odomice RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
