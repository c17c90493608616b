// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/simulator_faults.hpp"

#include <algorithm>

namespace odomice::ui {
namespace {

// The values of five-one-lifting.json, five-slow-sensor.json and
// five-wrong-height.json (their comments say why).
constexpr double kLiftOffRateHz = 0.5;
constexpr double kLiftOffMinS = 0.1, kLiftOffMaxS = 0.5;
constexpr double kSlowSensorMps = 0.7;
constexpr double kWrongHeightNoiseGain = 10.0;
constexpr double kWrongHeightScale = 0.97;

}  // namespace

bool SimulatorFaults::on(GuiFault fault) const noexcept {
  switch (fault) {
    case GuiFault::lifting_off: return lifting_off;
    case GuiFault::too_slow: return too_slow;
    case GuiFault::wrong_height: return wrong_height;
  }
  return false;
}

void SimulatorFaults::set(GuiFault fault, bool value) noexcept {
  switch (fault) {
    case GuiFault::lifting_off: lifting_off = value; break;
    case GuiFault::too_slow: too_slow = value; break;
    case GuiFault::wrong_height: wrong_height = value; break;
  }
}

std::size_t faulty_mouse(GuiFault fault, std::size_t mouse_count) noexcept {
  const std::size_t wanted = fault == GuiFault::lifting_off ? 1 : fault == GuiFault::too_slow ? 2 : 3;
  return mouse_count == 0 ? 0 : std::min(wanted, mouse_count - 1);
}

SimulatedRobot with_faults(SimulatedRobot robot, const SimulatorFaults& faults) {
  const std::size_t n = robot.mice.size();
  if (n == 0) return robot;
  if (faults.lifting_off) {
    SimulatedMouse& m = robot.mice[faulty_mouse(GuiFault::lifting_off, n)];
    m.lift_off_rate_hz = kLiftOffRateHz;
    m.lift_off_min_s = kLiftOffMinS;
    m.lift_off_max_s = kLiftOffMaxS;
  }
  if (faults.too_slow) {
    SimulatedMouse& m = robot.mice[faulty_mouse(GuiFault::too_slow, n)];
    m.max_speed_mps = kSlowSensorMps;
    m.truth.max_speed_mps = kSlowSensorMps;  // the true mice are the simulator's calibration
  }
  if (faults.wrong_height) {
    SimulatedMouse& m = robot.mice[faulty_mouse(GuiFault::wrong_height, n)];
    m.noise_gain = kWrongHeightNoiseGain;
    m.scale_error = kWrongHeightScale;
  }
  return robot;
}

}  // namespace odomice::ui
