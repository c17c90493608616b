#include "trajectory.hpp"

#include <algorithm>
#include <cmath>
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
    case Scenario::arcs: {
      const double motion_s = o.duration_s - 2.0 * o.idle_s;
      std::size_t i = 0;
      do {
        const ArcPiece& p = kArcsPattern[i % std::size(kArcsPattern)];
        const double k = std::abs(p.curvature_1_m);
        const double v = k > 0 ? std::min(o.arcs_speed_m_s, kArcsMaxTurnRate_rad_s / k) : o.arcs_speed_m_s;
        const double a = k > 0 ? std::min(o.accel_m_s2, o.angular_accel_rad_s2 / k) : o.accel_m_s2;
        tr.add_motion(StepTwist{1.0, 0.0, p.curvature_1_m}, p.length_m, v, a);
        ++i;
      } while (i < std::size(kArcsPattern) || tr.t_end_s() - tr.t_start_s() - o.idle_s < motion_s);
      break;
    }
  }
  tr.add_idle(o.idle_s);
  return tr;
}

}  // namespace odomice::sim
