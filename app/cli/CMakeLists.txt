add_executable(odomice
  main.cpp
  cli_support.cpp
  recording_summary.cpp
  cmd_simulate.cpp
  cmd_info.cpp
  cmd_track.cpp
  cmd_calibrate.cpp
  cmd_export.cpp
  cmd_devices.cpp
  cmd_record.cpp
  cmd_udev_rule.cpp
  cmd_serve.cpp
  live_cli.cpp)
target_link_libraries(odomice PRIVATE odomice::core odomice::remote odomice_warnings CLI11::CLI11
                                      nlohmann_json::nlohmann_json)
if(ODOMICE_PCH)  # CLI11 alone is ~7.7 s of each command's ~11 s compile
  target_precompile_headers(odomice PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <string> <vector>)
endif()
set_source_files_properties(cmd_serve.cpp PROPERTIES
  COMPILE_DEFINITIONS ODOMICE_VERSION="${PROJECT_VERSION}")
install(TARGETS odomice RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
