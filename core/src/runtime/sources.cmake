# Sources of the robot runtime (odomice/odometer.hpp, tracker.hpp,
# tracking_run.hpp, udev_rule.hpp):
# target_sources on odomice_core.
target_sources(odomice_core PRIVATE
  src/runtime/odometer.cpp
  src/runtime/tracker.cpp
  src/runtime/tracking_run.cpp
  src/runtime/open_odometer.cpp
  src/runtime/udev_rule.cpp)
