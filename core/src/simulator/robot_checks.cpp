// SPDX-License-Identifier: MIT
#include "robot_checks.hpp"

#include <cmath>
#include <string>

namespace odomice::sim {
namespace {

bool finite_at_least(double v, double min) { return std::isfinite(v) && v >= min; }

}  // namespace

std::optional<Error> check_robot(const SimulatedRobot& robot) {
  auto bad = [](std::string what) {
    return Error{Errc::invalid_argument, "simulator: " + std::move(what)};
  };
  if (robot.mice.empty()) return bad("the robot has no mice");
  if (robot.mice.size() > 256) return bad("more than 256 mice");
  if (!std::isfinite(robot.surface_scale) || !(robot.surface_scale > 0.0))
    return bad("surface_scale must be finite and > 0");
  for (std::size_t i = 0; i < robot.surface_patches.size(); ++i) {
    const SurfacePatch& p = robot.surface_patches[i];
    const std::string me = "surface_patches[" + std::to_string(i) + "]: ";
    if (!std::isfinite(p.x_min_m) || !std::isfinite(p.x_max_m) || !std::isfinite(p.y_min_m) ||
        !std::isfinite(p.y_max_m) || !(p.x_min_m < p.x_max_m) || !(p.y_min_m < p.y_max_m))
      return bad(me + "x and y ranges must be finite with min < max");
    if (!(p.scale > 0.0) || !std::isfinite(p.scale)) return bad(me + "scale must be > 0");
  }
  for (std::size_t i = 0; i < robot.mice.size(); ++i) {
    const SimulatedMouse& m = robot.mice[i];
    const std::string me = "mouse " + std::to_string(i) + ": ";
    const MouseModel& t = m.truth;
    if (!std::isfinite(t.theta_rad) || !std::isfinite(t.position_m.x) || !std::isfinite(t.position_m.y))
      return bad(me + "theta_rad and position_m must be finite");
    if (!std::isfinite(t.counts_per_m.x) || !std::isfinite(t.counts_per_m.y) ||
        !(t.counts_per_m.x > 0.0) || !(t.counts_per_m.y > 0.0))
      return bad(me + "counts_per_m must be finite and > 0");
    if (!(m.poll_hz >= 1.0 && m.poll_hz <= 8000.0)) return bad(me + "poll_hz must be in [1, 8000]");
    if (!finite_at_least(m.jitter_us, 0.0)) return bad(me + "jitter_us must be >= 0");
    if (!finite_at_least(m.noise_fraction, 0.0)) return bad(me + "noise_fraction must be >= 0");
    if (!(m.scale_error > 0.0) || !std::isfinite(m.scale_error)) return bad(me + "scale_error must be > 0");
    if (!(m.dropout_probability >= 0.0 && m.dropout_probability < 1.0))
      return bad(me + "dropout_probability must be in [0, 1)");
    if (!finite_at_least(m.max_speed_mps, 0.0)) return bad(me + "max_speed_mps must be >= 0 (0: no limit)");
    for (const LiftOff& l : m.lift_offs)
      if (!std::isfinite(l.t_s) || !(l.duration_s > 0.0) || !std::isfinite(l.duration_s))
        return bad(me + "lift_offs need a finite t_s and a duration_s > 0");
    if (!finite_at_least(m.lift_off_rate_hz, 0.0)) return bad(me + "lift_off_rate_hz must be >= 0");
    if (!(m.lift_off_min_s > 0.0) || !(m.lift_off_min_s <= m.lift_off_max_s) || !std::isfinite(m.lift_off_max_s))
      return bad(me + "lift_off_min_s and lift_off_max_s must be 0 < min <= max");
    if (!(m.noise_gain > 0.0) || !std::isfinite(m.noise_gain)) return bad(me + "noise_gain must be > 0");
    if (!finite_at_least(m.stall_rate_hz, 0.0)) return bad(me + "stall_rate_hz must be >= 0");
    if (!(m.stall_s > 0.0) || !std::isfinite(m.stall_s)) return bad(me + "stall_s must be > 0");
  }
  return std::nullopt;
}

}  // namespace odomice::sim
