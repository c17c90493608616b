// SPDX-License-Identifier: MIT
// odomice/speed_limit.hpp — the tracking speed limit a mouse is held to,
// for the programs that show it beside Step::sensor_speed_mps (the health
// channel, the MCAP export, the Odometer, the GUI's gauge).
//
// The estimator marks a mouse `saturated` when the speed of its sensor that
// a step's twist implies nears this limit: EstimatorOptions'
// max_sensor_speed_mps when set (the command line's override for every
// mouse), else the calibration's MouseModel::max_speed_mps (default
// kDefaultMaxSensorSpeedMps, 0.7 m/s).
#pragma once

#include <vector>

#include "odomice/estimator.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice {

inline double speed_limit_mps(const MouseModel& mouse, const EstimatorOptions& options) noexcept {
  return options.max_sensor_speed_mps > 0.0 ? options.max_sensor_speed_mps : mouse.max_speed_mps;
}

// `mice` with each max_speed_mps replaced by the limit `options` hold it to.
inline std::vector<MouseModel> with_speed_limits(std::vector<MouseModel> mice, const EstimatorOptions& options) {
  for (MouseModel& m : mice) m.max_speed_mps = speed_limit_mps(m, options);
  return mice;
}

}  // namespace odomice
