# Sources of the live-mice area (target_sources on odomice_core).
