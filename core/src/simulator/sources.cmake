# Sources of the simulator area; owned by that area (target_sources on odomice_core).
