// SPDX-License-Identifier: MIT
// pose_algebra.hpp — SE(2) composition for tests that check a path against a
// reference moved by a pose reset or a start pose (tests/support is on every
// Qt test's include path).
#pragma once

#include <cmath>

#include "odomice/pose.hpp"

namespace odomice::test {

// The pose `b` (relative to the start) continued from `a`: a ∘ b.
inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.phi_rad), s = std::sin(a.phi_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, a.phi_rad + b.phi_rad};
}

// a⁻¹: compose(inverse(a), a) is the origin.
inline Pose2 inverse(const Pose2& a) {
  const double c = std::cos(a.phi_rad), s = std::sin(a.phi_rad);
  return {-c * a.x_m - s * a.y_m, s * a.x_m - c * a.y_m, -a.phi_rad};
}

}  // namespace odomice::test
