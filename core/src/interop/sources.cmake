# Interop area: MCAP export of a run (hand-written writer: Debian packages no MCAP library).
target_sources(odomice_core PRIVATE
  src/interop/mcap_writer.cpp
  src/interop/foxglove_json.cpp
  src/interop/run_mcap.cpp)
