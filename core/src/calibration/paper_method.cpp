// SPDX-License-Identifier: MIT
#include "paper_method.hpp"

#include <cmath>
#include <numbers>

#include "odomice/pose.hpp"
#include "problem.hpp"

namespace odomice::calib {

std::vector<MouseModel> paper_solution(const Maneuver& forward, const Maneuver& spin) {
  const std::size_t k = forward.total.size();
  std::vector<MouseModel> mice(k);
  const double omega = 2.0 * std::numbers::pi * spin.turns;
  for (std::size_t i = 0; i < k; ++i) {
    const CountSum& f = forward.total[i];
    MouseModel& m = mice[i];
    m.theta_rad = wrap_angle(std::atan2(0.0, forward.distance_m) - std::atan2(-f.dx, -f.dy));
    const double c = std::hypot(f.dx, f.dy) / std::abs(forward.distance_m);
    m.counts_per_m = Vec2{c, c};
    const Eigen::Vector2d d = displacement(m.theta_rad, c, c, spin.total[i]);
    m.position_m = Vec2{d.y() / omega, -d.x() / omega};
  }
  return mice;
}

}  // namespace odomice::calib
