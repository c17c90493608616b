# Sources of the recording area; owned by that area (target_sources on odomice_core).
