# SPDX-License-Identifier: MIT
# Sources of the robot runtime (odomice/odometer.hpp) and the one tracking
# run every program uses (tracker.hpp, tracking_run.hpp with its seekable
# replay's frame_log.hpp):
# target_sources on odomice_core.
target_sources(odomice_core PRIVATE
  src/runtime/odometer.cpp
  src/runtime/tracker.cpp
  src/runtime/tracking_run.cpp
  src/runtime/frame_log.cpp
  src/runtime/open_odometer.cpp)
