# SPDX-License-Identifier: MIT
# Interop area: MCAP export of a run (hand-written writer: Debian packages no MCAP library).
target_sources(odomice_core PRIVATE
  src/interop/mcap_writer.cpp
  src/interop/zstd_compressor.cpp
  src/interop/foxglove_json.cpp
  src/interop/foxglove_schemas.cpp
  src/interop/raw_frames_decoder.cpp
  src/interop/foxglove_client.cpp
  src/interop/run_mcap.cpp)
# zstd-compressed chunks; private: no libzstd in the installed headers.
target_link_libraries(odomice_core PRIVATE PkgConfig::LIBZSTD)

# The remote protocol (docs/remote-protocol.md) is public API of the core:
# odomice/foxglove_protocol.hpp (names), foxglove_json.hpp (encoding),
# foxglove_decode.hpp (decoding), used by the MCAP export, odomice_remote
# and odomice-gui alike.
