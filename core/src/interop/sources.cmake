# Interop area: MCAP export of a run (hand-written writer: Debian packages no MCAP library).
target_sources(odomice_core PRIVATE
  src/interop/mcap_writer.cpp
  src/interop/zstd_compressor.cpp
  src/interop/foxglove_json.cpp
  src/interop/run_mcap.cpp)
# zstd-compressed chunks; private: no libzstd in the installed headers.
target_link_libraries(odomice_core PRIVATE PkgConfig::LIBZSTD)

# The Foxglove JSON builders (src/interop/foxglove_json.hpp) for in-tree users
# other than the core (odomice_remote, tests): a build-tree include path only,
# never installed, so the robot's installed odomice::core API stays as it is.
add_library(odomice_foxglove_json INTERFACE)
target_include_directories(odomice_foxglove_json INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/interop)
target_link_libraries(odomice_foxglove_json INTERFACE odomice::core)
