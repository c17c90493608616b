# Sources of the estimator area; owned by that area (target_sources on odomice_core).
