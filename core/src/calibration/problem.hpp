// SPDX-License-Identifier: MIT
// problem.hpp — the calibration's weighted residuals, shared by both methods.
//
// Parameters per mouse: θ, mx, my, u_x, u_y with c = c_ref / u (u ≈ 1, so
// every parameter is O(0.1–1) and finite differences are well scaled). With
// `tied`, u_x and u_y are one parameter (c_x = c_y).
//
// Residual of mouse i in a maneuver of known twist (V, Ω):
//     w_i · (R(θ_i)·[−Σdy·u_y, −Σdx·u_x]/c_ref_i − V − Ω·J·m_i)
// and, per free-drive step, the same against the twist fitted to that step
// (variable projection: the twist is eliminated in closed form), expressed
// in the mouse's counts (÷ c_ref): in metres, shrinking resolutions would
// shrink every drive residual, and an untied fit without a lateral push
// collapses that way (measured: c off by 10⁸ %). Weights
// w = 1/σ, σ² = f²·path + q²: f = 5e-4 m/√m is the count-noise random walk
// of the estimator's model, q one count (quantisation of the sums; two
// interpolated boundaries per drive step).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "odomice/calibration_solver.hpp"

namespace odomice::calib {

inline constexpr double kNoiseMPerSqrtM = 5e-4;

// The integrated body twist a maneuver of known kind imposes (not drives).
struct KnownTwist {
  double vx = 0.0, vy = 0.0, omega = 0.0;
};
KnownTwist known_twist(const Maneuver& m) noexcept;

// Mouse-frame counts to robot-frame metres with given θ and resolutions.
Eigen::Vector2d displacement(double theta, double cx, double cy, const CountSum& s) noexcept;

class Problem {
 public:
  // `active[j][i]`: mouse i takes part in maneuver j. `start` gives the
  // reference resolutions and the weights (fixed during the solve).
  // `axis_ratio_sigma` > 0 (untied only) adds, per mouse, the prior
  // residual ln(c_x / c_y) / axis_ratio_sigma ("a sensor's two axes agree
  // to about this fraction"): the uncertainty of a tied fit, whose c_x = c_y
  // is an assumption, is taken from this problem at the tied solution.
  Problem(const std::vector<Maneuver>& maneuvers, std::vector<std::vector<bool>> active,
          const std::vector<MouseModel>& start, bool tied, double axis_ratio_sigma = 0.0);

  std::size_t mouse_count() const noexcept { return c_ref_.size(); }
  Eigen::Index parameter_count() const noexcept { return n_params_; }
  Eigen::Index residual_count() const noexcept { return n_residuals_; }
  // Twists fitted in drive steps (3 unknowns each, for the degrees of freedom).
  std::size_t eliminated_count() const noexcept { return 3 * drive_steps_; }

  Eigen::VectorXd pack(const std::vector<MouseModel>& mice) const;
  void unpack(const Eigen::VectorXd& p, std::vector<MouseModel>& mice) const;

  void residuals(const Eigen::VectorXd& p, Eigen::VectorXd& r) const;
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& p) const;  // central differences

  // Unweighted residual RMS in metres per maneuver (all mice, per mouse).
  std::vector<ManeuverResidual> maneuver_residuals(const std::vector<MouseModel>& mice) const;

  // Index of mouse i's parameter k (0 θ, 1 mx, 2 my, 3 u_x, 4 u_y).
  Eigen::Index index(std::size_t mouse, int k) const noexcept;
  double c_ref(std::size_t mouse) const noexcept { return c_ref_[mouse]; }

 private:
  const std::vector<Maneuver>& maneuvers_;
  std::vector<std::vector<bool>> active_;
  std::vector<double> c_ref_;
  bool tied_;
  double axis_ratio_sigma_ = 0.0;
  Eigen::Index n_params_ = 0;
  Eigen::Index n_residuals_ = 0;
  std::size_t drive_steps_ = 0;
  // Weights: known-twist maneuvers [j][i]; drive steps [j][k][i] (0 = unused).
  std::vector<std::vector<double>> w_;
  std::vector<std::vector<std::vector<double>>> w_steps_;

  template <class Visit>
  void for_each_residual(const std::vector<MouseModel>& mice, Visit&& visit) const;
};

}  // namespace odomice::calib
