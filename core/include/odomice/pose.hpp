// SPDX-License-Identifier: MIT
// odomice/pose.hpp — planar poses and body twists, SI units (REP 103 frames).
#pragma once

namespace odomice {

// Robot pose in the world frame: position in metres, heading in radians (CCW).
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double phi_rad = 0.0;
};

struct TimedPose {
  double t_s = 0.0;
  Pose2 pose;
};

// Body twist integrated over one step: the robot-frame displacement
// V = ∫v dt (metres) and the rotation Ω = ∫ω dt (radians).
struct StepTwist {
  double vx_m = 0.0;
  double vy_m = 0.0;
  double omega_rad = 0.0;
};

// Advances `pose` by the SE(2) exponential of `twist`, taken from the heading
// at the start of the step (exact for constant body velocity over the step).
Pose2 integrate_se2(const Pose2& pose, const StepTwist& twist) noexcept;

// Wraps an angle to (-π, π].
double wrap_angle(double angle_rad) noexcept;

}  // namespace odomice
