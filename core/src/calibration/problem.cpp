// SPDX-License-Identifier: MIT
#include "problem.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "odomice/estimator.hpp"

namespace odomice::calib {
namespace {

// Drive steps in which no mouse moved this far carry no information (only
// noise-free zeros that would flatter the residual variance).
constexpr double kMinStepMotionM = 5e-4;

double length_m(const CountSum& s, double c) { return std::hypot(s.dx, s.dy) / c; }

double weight(double path_m, double c, double quantisation_counts) {
  const double q = quantisation_counts / c;
  return 1.0 / std::sqrt(kNoiseMPerSqrtM * kNoiseMPerSqrtM * path_m + q * q);
}

}  // namespace

KnownTwist known_twist(const Maneuver& m) noexcept {
  switch (m.kind) {
    case ManeuverKind::forward: return {m.distance_m, 0.0, 0.0};
    case ManeuverKind::lateral: return {0.0, m.distance_m, 0.0};
    case ManeuverKind::spin: return {0.0, 0.0, 2.0 * std::numbers::pi * m.turns};
    case ManeuverKind::drive: break;
  }
  return {};
}

Eigen::Vector2d displacement(double theta, double cx, double cy, const CountSum& s) noexcept {
  // docs/design.md#frames-and-conventions: (forward, left) =
  // (−Δy / c_y, −Δx / c_x), rotated by θ.
  const double fwd = -s.dy / cy, left = -s.dx / cx;
  const double c = std::cos(theta), sn = std::sin(theta);
  return {c * fwd - sn * left, sn * fwd + c * left};
}

Problem::Problem(const std::vector<Maneuver>& maneuvers, std::vector<std::vector<bool>> active,
                 const std::vector<MouseModel>& start, bool tied, double axis_ratio_sigma)
    : maneuvers_(maneuvers),
      active_(std::move(active)),
      tied_(tied),
      axis_ratio_sigma_(tied ? 0.0 : std::max(0.0, axis_ratio_sigma)) {
  const std::size_t k = start.size();
  for (const MouseModel& m : start)
    c_ref_.push_back(tied ? 0.5 * (m.counts_per_m.x + m.counts_per_m.y)
                          : std::sqrt(m.counts_per_m.x * m.counts_per_m.y));
  n_params_ = static_cast<Eigen::Index>(k * (tied ? 4 : 5));
  if (axis_ratio_sigma_ > 0.0) n_residuals_ += static_cast<Eigen::Index>(k);
  w_.assign(maneuvers.size(), std::vector<double>(k, 0.0));
  w_steps_.resize(maneuvers.size());
  for (std::size_t j = 0; j < maneuvers.size(); ++j) {
    const Maneuver& man = maneuvers[j];
    if (man.kind != ManeuverKind::drive) {
      for (std::size_t i = 0; i < k; ++i) {
        if (!active_[j][i]) continue;
        w_[j][i] = weight(length_m(man.total[i], c_ref_[i]), c_ref_[i], 1.0);
        n_residuals_ += 2;
      }
      continue;
    }
    for (const auto& step : man.steps) {
      std::vector<double> w(k, 0.0);
      std::size_t used = 0;
      double moved = 0.0;
      for (std::size_t i = 0; i < k; ++i) {
        if (!active_[j][i]) continue;
        const double l = length_m(step[i], c_ref_[i]);
        moved = std::max(moved, l);
        w[i] = weight(l, c_ref_[i], std::sqrt(2.0));
        ++used;
      }
      if (used < 2 || moved < kMinStepMotionM) w.clear();
      else {
        n_residuals_ += static_cast<Eigen::Index>(2 * used);
        ++drive_steps_;
      }
      w_steps_[j].push_back(std::move(w));
    }
  }
}

Eigen::Index Problem::index(std::size_t mouse, int k) const noexcept {
  const auto per = static_cast<Eigen::Index>(tied_ ? 4 : 5);
  if (tied_ && k == 4) k = 3;
  return static_cast<Eigen::Index>(mouse) * per + k;
}

Eigen::VectorXd Problem::pack(const std::vector<MouseModel>& mice) const {
  Eigen::VectorXd p(n_params_);
  for (std::size_t i = 0; i < mice.size(); ++i) {
    p[index(i, 0)] = mice[i].theta_rad;
    p[index(i, 1)] = mice[i].position_m.x;
    p[index(i, 2)] = mice[i].position_m.y;
    if (tied_) {
      p[index(i, 3)] = c_ref_[i] / (0.5 * (mice[i].counts_per_m.x + mice[i].counts_per_m.y));
    } else {
      p[index(i, 3)] = c_ref_[i] / mice[i].counts_per_m.x;
      p[index(i, 4)] = c_ref_[i] / mice[i].counts_per_m.y;
    }
  }
  return p;
}

void Problem::unpack(const Eigen::VectorXd& p, std::vector<MouseModel>& mice) const {
  for (std::size_t i = 0; i < mice.size(); ++i) {
    mice[i].theta_rad = p[index(i, 0)];
    mice[i].position_m = Vec2{p[index(i, 1)], p[index(i, 2)]};
    mice[i].counts_per_m = Vec2{c_ref_[i] / p[index(i, 3)], c_ref_[i] / p[index(i, 4)]};
  }
}

template <class Visit>
void Problem::for_each_residual(const std::vector<MouseModel>& mice, Visit&& visit) const {
  const std::size_t k = mice.size();
  std::vector<Vec2> pos(k), disp(k);
  std::vector<double> w2(k);
  std::vector<Eigen::Vector2d> d(k);
  for (std::size_t j = 0; j < maneuvers_.size(); ++j) {
    const Maneuver& man = maneuvers_[j];
    if (man.kind != ManeuverKind::drive) {
      const KnownTwist t = known_twist(man);
      for (std::size_t i = 0; i < k; ++i) {
        if (w_[j][i] == 0.0) continue;
        const MouseModel& m = mice[i];
        const Eigen::Vector2d di =
            displacement(m.theta_rad, m.counts_per_m.x, m.counts_per_m.y, man.total[i]);
        const Eigen::Vector2d model{t.vx - t.omega * m.position_m.y, t.vy + t.omega * m.position_m.x};
        visit(j, i, Eigen::Vector2d(di - model), w_[j][i]);
      }
      continue;
    }
    for (std::size_t s = 0; s < man.steps.size(); ++s) {
      const auto& w = w_steps_[j][s];
      if (w.empty()) continue;
      std::size_t n = 0;
      std::vector<std::size_t> which;
      for (std::size_t i = 0; i < k; ++i) {
        if (w[i] == 0.0) continue;
        const MouseModel& m = mice[i];
        d[i] = displacement(m.theta_rad, m.counts_per_m.x, m.counts_per_m.y, man.steps[s][i]);
        pos[n] = m.position_m;
        disp[n] = Vec2{d[i].x(), d[i].y()};
        w2[n] = w[i] * w[i];
        ++n;
      }
      const StepTwist t = fit_twist(pos.data(), disp.data(), w2.data(), n);
      for (std::size_t i = 0; i < k; ++i) {
        if (w[i] == 0.0) continue;
        const MouseModel& m = mice[i];
        const Eigen::Vector2d model{t.vx_m - t.omega_rad * m.position_m.y,
                                    t.vy_m + t.omega_rad * m.position_m.x};
        visit(j, i, Eigen::Vector2d(d[i] - model), w[i]);
      }
    }
  }
}

void Problem::residuals(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
  std::vector<MouseModel> mice(mouse_count());
  unpack(p, mice);
  r.resize(n_residuals_);
  Eigen::Index n = 0;
  for_each_residual(mice, [&](std::size_t j, std::size_t i, const Eigen::Vector2d& e, double w) {
    if (maneuvers_[j].kind == ManeuverKind::drive) {
      // In the mouse's counts ÷ c_ref (header): the noise is in counts.
      const MouseModel& m = mice[i];
      const double c = std::cos(m.theta_rad), sn = std::sin(m.theta_rad);
      const double fwd = c * e.x() + sn * e.y(), left = -sn * e.x() + c * e.y();
      r[n++] = w * fwd * m.counts_per_m.y / c_ref_[i];
      r[n++] = w * left * m.counts_per_m.x / c_ref_[i];
      return;
    }
    r[n++] = w * e.x();
    r[n++] = w * e.y();
  });
  if (axis_ratio_sigma_ > 0.0)  // c = c_ref / u: ln(c_x / c_y) = ln(u_y / u_x)
    for (std::size_t i = 0; i < mouse_count(); ++i)
      r[n++] = std::log(p[index(i, 4)] / p[index(i, 3)]) / axis_ratio_sigma_;
}

Eigen::MatrixXd Problem::jacobian(const Eigen::VectorXd& p) const {
  Eigen::MatrixXd jac(n_residuals_, n_params_);
  Eigen::VectorXd plus, minus;
  Eigen::VectorXd q = p;
  for (Eigen::Index c = 0; c < n_params_; ++c) {
    // The model is smooth (rotations, ratios); 1e-6 of an O(1) parameter
    // balances truncation (∝ h²) against rounding (∝ 1e-16 / h).
    const double h = 1e-6 * std::max(1.0, std::abs(p[c]));
    q[c] = p[c] + h;
    residuals(q, plus);
    q[c] = p[c] - h;
    residuals(q, minus);
    q[c] = p[c];
    jac.col(c) = (plus - minus) / (2.0 * h);
  }
  return jac;
}

std::vector<ManeuverResidual> Problem::maneuver_residuals(const std::vector<MouseModel>& mice) const {
  const std::size_t k = mice.size();
  std::vector<std::vector<double>> sum(maneuvers_.size(), std::vector<double>(k, 0.0));
  std::vector<std::vector<std::size_t>> count(maneuvers_.size(), std::vector<std::size_t>(k, 0));
  for_each_residual(mice, [&](std::size_t j, std::size_t i, const Eigen::Vector2d& e, double) {
    sum[j][i] += e.squaredNorm();
    ++count[j][i];
  });
  std::vector<ManeuverResidual> out;
  for (std::size_t j = 0; j < maneuvers_.size(); ++j) {
    ManeuverResidual r;
    r.kind = maneuvers_[j].kind;
    r.origin = maneuvers_[j].origin;
    double all = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < k; ++i) {
      r.per_mouse_m.push_back(count[j][i] ? std::sqrt(sum[j][i] / double(count[j][i])) : 0.0);
      all += sum[j][i];
      n += count[j][i];
    }
    r.rms_m = n ? std::sqrt(all / double(n)) : 0.0;
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace odomice::calib
