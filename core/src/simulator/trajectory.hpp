// SPDX-License-Identifier: MIT
// trajectory.hpp — the simulated robot's motion, apart from the mice.
//
// A trajectory is a chain of segments. Within a segment the body twist keeps
// one direction ξ = (vx, vy, ω) per unit of progress s, and s(t) follows a
// trapezoidal speed profile from rest to rest (or stays 0 for idle). Because
// the direction is constant, the pose is exactly exp(s·ξ) applied to the
// segment's start pose, and a sensor at m moves by s·((vx, vy) + ω·J·m) in
// the robot frame — no numerical integration anywhere.
#pragma once

#include <cstddef>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/pose.hpp"
#include "odomice/simulator.hpp"

namespace odomice::sim {

// s(t) on [0, duration]: accelerate at `accel`, cruise at `peak`, decelerate.
struct SpeedProfile {
  double length = 0.0;    // total progress (≥ 0)
  double accel = 1.0;     // progress units / s²
  double peak = 0.0;      // reached speed (≤ the requested maximum)
  double t_ramp_s = 0.0;  // duration of each ramp
  double t_cruise_s = 0.0;

  static SpeedProfile trapezoid(double length, double max_speed, double accel);
  double duration_s() const noexcept { return 2.0 * t_ramp_s + t_cruise_s; }
  double progress_at(double t_s) const noexcept;  // clamped to [0, length]
  double speed_at(double t_s) const noexcept;     // ds/dt, 0 outside the profile
};

struct Segment {
  double t_start_s = 0.0;  // on the stream clock
  StepTwist direction;     // body twist per unit of progress (zero: idle)
  SpeedProfile profile;    // idle: length 0, t_cruise_s = its duration
  Pose2 start_pose;

  double t_end_s() const noexcept { return t_start_s + profile.duration_s(); }
};

class Trajectory {
 public:
  explicit Trajectory(double t_start_s) : t_end_s_(t_start_s), t_start_s_(t_start_s) {}

  void add_idle(double duration_s);
  // `amount` is signed progress along `unit` (metres or radians).
  void add_motion(const StepTwist& unit, double amount, double max_speed, double accel);

  const std::vector<Segment>& segments() const noexcept { return segments_; }
  double t_start_s() const noexcept { return t_start_s_; }
  double t_end_s() const noexcept { return t_end_s_; }
  double path_length_m() const noexcept { return path_length_m_; }
  Pose2 end_pose() const noexcept { return end_pose_; }

  Pose2 pose_at(double t_s) const noexcept;
  // Poses every period_s from the start, plus exactly the end.
  std::vector<TimedPose> sample(double period_s) const;

 private:
  std::vector<Segment> segments_;
  double t_end_s_;
  double t_start_s_;
  double path_length_m_ = 0.0;
  Pose2 end_pose_;
};

// The scenario (docs/design.md#simulator), starting at t_start_s (idle first and last).
Result<Trajectory> build_trajectory(const SimulationOptions& options, double t_start_s);

}  // namespace odomice::sim
