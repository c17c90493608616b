// SPDX-License-Identifier: MIT
// odomice/mouse_model.hpp — one calibrated mouse and the whole calibration.
//
// Conventions (docs/design.md#frames-and-conventions): θ is the angle of the mouse's nose from the
// robot x axis (CCW), position_m the sensor in the robot frame, and
// counts_per_m the resolution along REL_X and REL_Y. evdev's axes are
// mirrored w.r.t. the robot frame (REL_X right, REL_Y backwards), so counts
// (Δx, Δy) move the sensor by  d = R(θ) · [−Δy / c_y, −Δx / c_x]ᵀ.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"

namespace odomice {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

// Which physical device a calibrated mouse is (matched by port, node, order).
struct DeviceRef {
  std::string port;
  std::string name;
  std::string node;
  friend bool operator==(const DeviceRef&, const DeviceRef&) = default;
};

// The speed up to which a mouse's sensor is assumed to track when its
// calibration does not say: the paper's PAW3601 is rated 28 in/s (0.71 m/s);
// most office mice are rated 0.6–1.5 m/s. Past it a sensor under-reads and
// then loses track (the estimator marks it `saturated`).
inline constexpr double kDefaultMaxSensorSpeedMps = 0.7;

struct MouseModel {
  DeviceRef device;
  double theta_rad = 0.0;
  Vec2 position_m;
  Vec2 counts_per_m{1.0, 1.0};  // along REL_X, REL_Y
  // Tracking speed limit of the sensor over its surface (calibration key
  // "max_speed_mps", optional; written only when not the default).
  double max_speed_mps = kDefaultMaxSensorSpeedMps;

  // Sensor displacement in the robot frame, metres, for counts (dx, dy).
  Vec2 displacement_m(double dx_counts, double dy_counts) const noexcept;

  // Inverse of displacement_m: the (fractional) counts a displacement produces.
  Vec2 counts_for(const Vec2& displacement_m) const noexcept;
};

struct Calibration {
  std::string surface;
  std::vector<MouseModel> mice;
  // Every key of the file we do not model (top level and per mouse), kept as
  // serialized JSON so a rewrite preserves it. Owned by calibration_file.
  std::string preserved_json;
};

// For each device of a source, the index of its calibrated mouse (-1: none).
// Devices are matched to mice by port, then by node, then by order; order is
// used only where the device or the mouse has no port to compare. A device
// that declares no REL_X/REL_Y (DeviceInfo::reports_rel_xy false: a keyboard
// in a recording) is skipped silently; a mouse that matches none is left out
// with a warning naming it (log_warning), as is a calibrated mouse the source
// does not have. Fewer than two matched mice (one for a one-mouse
// calibration) is Errc::device_mismatch naming the mice that matched none.
Result<std::vector<int>> match_devices(const Calibration& calibration,
                                       const std::vector<DeviceInfo>& devices);

}  // namespace odomice
