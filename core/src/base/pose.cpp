// SPDX-License-Identifier: MIT
#include "odomice/pose.hpp"

#include <cmath>
#include <numbers>

namespace odomice {

double wrap_angle(double angle_rad) noexcept {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double a = std::remainder(angle_rad, two_pi);  // in [-π, π]
  if (a <= -std::numbers::pi) a += two_pi;
  return a;
}

Pose2 integrate_se2(const Pose2& pose, const StepTwist& twist) noexcept {
  // SE(2) exponential of (V, Ω): the body moves along a circular arc.
  // V_world = R(φ) · [ (sinΩ/Ω)·Vx − ((1−cosΩ)/Ω)·Vy,  ((1−cosΩ)/Ω)·Vx + (sinΩ/Ω)·Vy ]
  const double w = twist.omega_rad;
  double s, c;  // sinΩ/Ω and (1−cosΩ)/Ω, by series near zero
  if (std::abs(w) < 1e-6) {
    s = 1.0 - w * w / 6.0;
    c = w / 2.0 - w * w * w / 24.0;
  } else {
    s = std::sin(w) / w;
    c = (1.0 - std::cos(w)) / w;
  }
  const double bx = s * twist.vx_m - c * twist.vy_m;
  const double by = c * twist.vx_m + s * twist.vy_m;
  const double cp = std::cos(pose.phi_rad), sp = std::sin(pose.phi_rad);
  return Pose2{pose.x_m + cp * bx - sp * by, pose.y_m + sp * bx + cp * by,
               wrap_angle(pose.phi_rad + w)};
}

}  // namespace odomice
