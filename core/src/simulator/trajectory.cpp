// SPDX-License-Identifier: MIT
#include "trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace odomice::sim {
namespace {

constexpr double kPi = std::numbers::pi;
// Arcs are driven no faster than this turn rate (a differential drive with
// 0.2 m/s on a 0.25 m radius turns at 0.8 rad/s).
constexpr double kArcsMaxTurnRate_rad_s = 1.0;

StepTwist scaled(const StepTwist& t, double s) noexcept {
  return StepTwist{t.vx_m * s, t.vy_m * s, t.omega_rad * s};
}

Status check_positive(double v, const char* name) {
  if (!std::isfinite(v) || !(v > 0.0))
    return Error{Errc::invalid_argument,
                 std::string("simulator: ") + name + " must be a finite number > 0 (got " +
                     std::to_string(v) + ")"};
  return {};
}

Status check_finite(double v, const char* name) {
  if (!std::isfinite(v))
    return Error{Errc::invalid_argument, std::string("simulator: ") + name + " must be finite"};
  return {};
}

Status check_options(const SimulationOptions& o) {
  for (auto s : {check_positive(o.push_speed_m_s, "push_speed_m_s"),
                 check_positive(o.spin_rate_rad_s, "spin_rate_rad_s"),
                 check_positive(o.arcs_speed_m_s, "arcs_speed_m_s"),
                 check_positive(o.speed_m_s, "speed_m_s"),
                 check_positive(o.turn_rate_rad_s, "turn_rate_rad_s"),
                 check_positive(o.accel_m_s2, "accel_m_s2"),
                 check_positive(o.angular_accel_rad_s2, "angular_accel_rad_s2"),
                 check_positive(o.side_m, "side_m"),
                 check_positive(o.truth_period_s, "truth_period_s"),
                 check_finite(o.distance_m, "distance_m"), check_finite(o.turns, "turns"),
                 check_finite(o.idle_s, "idle_s"), check_finite(o.duration_s, "duration_s")})
    if (!s) return s;
  if (o.idle_s < 0.0) return Error{Errc::invalid_argument, "simulator: idle_s must be >= 0"};
  if (auto s = check_positive(o.seam_spacing_m, "seam_spacing_m"); !s) return s;
  if (!(o.seam_half_width_m >= 0.0 && o.seam_half_width_m < 0.5 * o.seam_spacing_m))
    return Error{Errc::invalid_argument, "simulator: seam_half_width_m must be in [0, seam_spacing_m / 2)"};
  // A week of simulated driving is far beyond any use and keeps times exact in µs.
  if (o.duration_s < 0.0 || o.duration_s > 7 * 24 * 3600.0)
    return Error{Errc::invalid_argument, "simulator: duration_s must be in [0, 604800]"};
  return {};
}

// One piece of the free-driving pattern: a straight (curvature 0) or an arc.
struct ArcPiece {
  double length_m;
  double curvature_1_m;  // > 0 turns left
};

// Mixed radii, both directions, some straight: 2.549 m per pass, turning
// 180° net, so two passes close the loop within a 1.75 m × 1.4 m box (a
// long drive stays on a EUROBOT table).
constexpr ArcPiece kArcsPattern[] = {
    {0.20, 0.0},                         // straight
    {0.40 * kPi / 2, 1.0 / 0.40},        // left, r 0.40 m, 90°
    {0.25 * kPi / 2, -1.0 / 0.25},       // right, r 0.25 m, 90°
    {0.15, 0.0},                         // straight
    {0.45 * kPi / 2, 1.0 / 0.45},        // left, r 0.45 m, 90°
    {0.30 * kPi / 2, 1.0 / 0.30},        // left, r 0.30 m, 90°
};

// The fast drive: a match robot's moves (a sensor's default limit,
// kDefaultMaxSensorSpeedMps, is 0.7 m/s; a match robot drives 1–2 m/s and
// turns at several rad/s).
constexpr double kFastSpeed_m_s = 1.6;
constexpr double kFastAccel_m_s2 = 2.5;
constexpr double kFastTurnRate_rad_s = 5.0;
constexpr double kFastAngularAccel_rad_s2 = 18.0;
constexpr double kFastDefaultDuration_s = 20.0;

struct Piece {
  StepTwist unit;  // per unit of progress
  double amount;   // signed progress (metres, or radians for a turn in place)
};

// One pass closes on itself (the identity), inside 2.5 m × 1.5 m (robot
// origin; 2.8 m × 1.8 m with a 0.3 m robot): straights reaching 1.6 m/s,
// turns in place reaching 5 rad/s both ways, 90° arcs of r 0.5 m at up to
// 1.4 m/s, a short reverse. ~13 s per pass.
constexpr Piece kFastPattern[] = {
    {{1, 0, 0}, 2.0},              // (0, 0) → (2, 0), 1.6 m/s
    {{0, 0, 1}, kPi / 2},          // face +y
    {{1, 0, 0}, 1.0},              // → (2, 1), 1.58 m/s
    {{1, 0, 2.0}, 0.5 * kPi / 2},  // left arc r 0.5 m → (1.5, 1.5), facing −x
    {{1, 0, 0}, 1.0},              // → (0.5, 1.5)
    {{1, 0, 2.0}, 0.5 * kPi / 2},  // left arc → (0, 1), facing −y
    {{1, 0, 0}, 1.0},              // → (0, 0)
    {{0, 0, 1}, kPi / 2},          // face +x
    {{0, 0, 1}, -kPi},             // half a turn clockwise ...
    {{0, 0, 1}, kPi},              // ... and back
    {{1, 0, 0}, -0.5},             // reverse
    {{1, 0, 0}, 0.5},              // and forward to the start
};

// The bumpy drive: the arcs pattern at a normal speed over the seams.
constexpr double kBumpySpeed_m_s = 0.4;
constexpr double kBumpyTurnRate_rad_s = 1.6;  // 0.4 m/s on the r 0.25 m arc
constexpr double kBumpyAccel_m_s2 = 0.5;
constexpr double kBumpyAngularAccel_rad_s2 = 2.0;
constexpr double kBumpyDefaultDuration_s = 30.0;

// The speed and acceleration limits of a move along `unit`, from the
// linear and the angular limits (an arc obeys both).
struct Limits {
  double speed, accel;
};
Limits limits_along(const StepTwist& unit, double speed, double turn_rate, double accel,
                    double angular_accel) {
  const double linear = std::hypot(unit.vx_m, unit.vy_m), angular = std::abs(unit.omega_rad);
  Limits l{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  if (linear > 0) l = {speed / linear, accel / linear};
  if (angular > 0) l = {std::min(l.speed, turn_rate / angular), std::min(l.accel, angular_accel / angular)};
  return l;
}

}  // namespace

SpeedProfile SpeedProfile::trapezoid(double length, double max_speed, double accel) {
  SpeedProfile p;
  p.length = length;
  p.accel = accel;
  if (length <= 0.0) return p;
  if (length >= max_speed * max_speed / accel) {  // reaches the cruise speed
    p.peak = max_speed;
    p.t_ramp_s = max_speed / accel;
    p.t_cruise_s = (length - max_speed * max_speed / accel) / max_speed;
  } else {  // triangle: accelerate half way, then brake
    p.peak = std::sqrt(length * accel);
    p.t_ramp_s = p.peak / accel;
  }
  return p;
}

double SpeedProfile::progress_at(double t) const noexcept {
  if (length <= 0.0 || t <= 0.0) return 0.0;
  const double t_brake = t_ramp_s + t_cruise_s;
  if (t < t_ramp_s) return 0.5 * accel * t * t;
  if (t < t_brake) return 0.5 * accel * t_ramp_s * t_ramp_s + peak * (t - t_ramp_s);
  const double left = duration_s() - t;
  if (left <= 0.0) return length;
  return length - 0.5 * accel * left * left;
}

double SpeedProfile::speed_at(double t) const noexcept {
  if (length <= 0.0 || t <= 0.0) return 0.0;
  if (t < t_ramp_s) return accel * t;
  if (t < t_ramp_s + t_cruise_s) return peak;
  const double left = duration_s() - t;
  return left <= 0.0 ? 0.0 : accel * left;
}

void Trajectory::add_idle(double duration_s) {
  if (duration_s <= 0.0) return;
  Segment seg;
  seg.t_start_s = t_end_s_;
  seg.profile.t_cruise_s = duration_s;
  seg.start_pose = end_pose_;
  segments_.push_back(seg);
  t_end_s_ = seg.t_end_s();
}

void Trajectory::add_motion(const StepTwist& unit, double amount, double max_speed, double accel) {
  if (amount == 0.0) return;
  Segment seg;
  seg.t_start_s = t_end_s_;
  seg.direction = scaled(unit, amount < 0.0 ? -1.0 : 1.0);
  seg.profile = SpeedProfile::trapezoid(std::abs(amount), max_speed, accel);
  seg.start_pose = end_pose_;
  segments_.push_back(seg);
  t_end_s_ = seg.t_end_s();
  end_pose_ = integrate_se2(end_pose_, scaled(seg.direction, seg.profile.length));
  path_length_m_ += seg.profile.length * std::hypot(unit.vx_m, unit.vy_m);
}

Pose2 Trajectory::pose_at(double t_s) const noexcept {
  if (segments_.empty() || t_s <= t_start_s_) return segments_.empty() ? Pose2{} : segments_[0].start_pose;
  if (t_s >= t_end_s_) return end_pose_;
  // Last segment starting at or before t_s.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                             [](double t, const Segment& s) { return t < s.t_start_s; });
  const Segment& seg = *(it - 1);
  const double s = seg.profile.progress_at(t_s - seg.t_start_s);
  return integrate_se2(seg.start_pose, scaled(seg.direction, s));
}

std::vector<TimedPose> Trajectory::sample(double period_s) const {
  std::vector<TimedPose> out;
  const double span = t_end_s_ - t_start_s_;
  const auto n = static_cast<std::size_t>(std::floor(span / period_s + 1e-9));
  out.reserve(n + 2);
  for (std::size_t j = 0; j <= n; ++j) {
    const double t = t_start_s_ + static_cast<double>(j) * period_s;
    if (t > t_end_s_ - 1e-9) break;
    out.push_back(TimedPose{t, pose_at(t)});
  }
  out.push_back(TimedPose{t_end_s_, end_pose_});
  return out;
}

Result<Trajectory> build_trajectory(const SimulationOptions& o, double t_start_s) {
  if (auto s = check_options(o); !s) return s.error();
  Trajectory tr(t_start_s);
  const StepTwist ahead{1.0, 0.0, 0.0}, left{0.0, 1.0, 0.0}, turn{0.0, 0.0, 1.0};
  auto move = [&](double d) { tr.add_motion(ahead, d, o.speed_m_s, o.accel_m_s2); };
  auto rotate = [&](double a) { tr.add_motion(turn, a, o.turn_rate_rad_s, o.angular_accel_rad_s2); };

  tr.add_idle(o.idle_s);
  switch (o.scenario) {
    case Scenario::forward:
      tr.add_motion(ahead, o.distance_m, o.push_speed_m_s, o.accel_m_s2);
      break;
    case Scenario::lateral:
      tr.add_motion(left, o.distance_m, o.push_speed_m_s, o.accel_m_s2);
      break;
    case Scenario::spin:
      tr.add_motion(turn, 2.0 * kPi * o.turns, o.spin_rate_rad_s, o.angular_accel_rad_s2);
      break;
    case Scenario::square:  // the paper's turn-move: turn first, then move
      for (int i = 0; i < 4; ++i) {
        rotate(kPi / 2);
        move(o.side_m);
      }
      break;
    case Scenario::umbmark_cw:  // Borenstein: drive a side, then turn (right for CW)
    case Scenario::umbmark_ccw: {
      const double sign = o.scenario == Scenario::umbmark_cw ? -1.0 : 1.0;
      for (int i = 0; i < 4; ++i) {
        move(o.side_m);
        rotate(sign * kPi / 2);
      }
      break;
    }
    case Scenario::arcs:
    case Scenario::bumpy: {
      const bool bumpy = o.scenario == Scenario::bumpy;
      const double speed = bumpy ? kBumpySpeed_m_s : o.arcs_speed_m_s;
      const double turn_rate = bumpy ? kBumpyTurnRate_rad_s : kArcsMaxTurnRate_rad_s;
      const double accel = bumpy ? kBumpyAccel_m_s2 : o.accel_m_s2;
      const double angular_accel = bumpy ? kBumpyAngularAccel_rad_s2 : o.angular_accel_rad_s2;
      const double duration_s = bumpy && o.duration_s == 0.0 ? kBumpyDefaultDuration_s : o.duration_s;
      const double motion_s = duration_s - 2.0 * o.idle_s;
      std::size_t i = 0;
      do {
        const ArcPiece& p = kArcsPattern[i % std::size(kArcsPattern)];
        const double k = std::abs(p.curvature_1_m);
        const double v = k > 0 ? std::min(speed, turn_rate / k) : speed;
        const double a = k > 0 ? std::min(accel, angular_accel / k) : accel;
        tr.add_motion(StepTwist{1.0, 0.0, p.curvature_1_m}, p.length_m, v, a);
        ++i;
      } while (i < std::size(kArcsPattern) || tr.t_end_s() - tr.t_start_s() - o.idle_s < motion_s);
      break;
    }
    case Scenario::fast: {
      const double duration_s = o.duration_s == 0.0 ? kFastDefaultDuration_s : o.duration_s;
      const double motion_s = duration_s - 2.0 * o.idle_s;
      std::size_t i = 0;
      while (tr.t_end_s() - tr.t_start_s() - o.idle_s < motion_s) {
        const Piece& p = kFastPattern[i++ % std::size(kFastPattern)];
        const Limits l = limits_along(p.unit, kFastSpeed_m_s, kFastTurnRate_rad_s, kFastAccel_m_s2,
                                      kFastAngularAccel_rad_s2);
        tr.add_motion(p.unit, p.amount, l.speed, l.accel);
      }
      break;
    }
  }
  tr.add_idle(o.idle_s);
  return tr;
}

}  // namespace odomice::sim
