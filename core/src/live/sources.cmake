# SPDX-License-Identifier: MIT
# Sources of the live-mice area (target_sources on odomice_core).
target_sources(odomice_core PRIVATE
  src/live/udev_discovery.cpp
  src/live/evdev_mouse.cpp
  src/live/live_source.cpp
  src/live/ps2_mouse.cpp
  src/live/stream_clock.cpp
  src/live/udev_rule.cpp)  # the rule hiding the calibrated mice from the desktop
