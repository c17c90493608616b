// SPDX-License-Identifier: MIT
// step_fit.hpp — one step's fit over the eligible mice, with leave-one-out.
//
// Given each mouse's displacement d_i over the step and which mice are
// measurements, fits the step (twist or the paper's point pairs) and, when
// asked, rejects outliers (paper §3.2): a mouse whose displacement disagrees
// with the fit of the OTHER mice (its deleted residual) by more than the
// threshold is a candidate; of the candidates, the one whose removal leaves
// the most consistent rest (smallest residual sum of squares, the paper's
// "transformation with the lowest overall error") is left out and the test
// repeated. At most (k − 1) / 2 mice are rejected per step: a majority stays.
//
// The same test runs first on each mouse's displacement summed over a recent
// window of steps. The twist model is exactly linear, so sums obey it too
// (Σd_i = ΣV + ΣΩ·J·m_i), while quantisation does not add up (cumulative
// counts telescope) and a scale fault does: a mouse 20 % off is caught in
// slow steps too, where its per-step error hides below the quantisation.
// Allocation-free after construction.
#pragma once

#include <cstdint>
#include <vector>

#include "odomice/estimator.hpp"

namespace odomice::est {

// How much larger than one mouse's own error the residual of a mouse at
// `mouse_m` against the (unweighted) twist fit of k >= 1 others at
// `others_m` is expected to be: sqrt(1 + 1/k + lever) (step_fit.cpp).
double deleted_residual_gain(const Vec2* others_m, std::size_t k, const Vec2& mouse_m) noexcept;

// The fitted motion of one step, as a predictor of sensor displacements.
struct StepModel {
  Method method = Method::twist;
  StepTwist twist;      // Method::twist
  RigidTransform2 rt;   // Method::paper
  double cos_w = 1.0, sin_w = 0.0;

  // Displacement, in the robot frame, of a sensor at m.
  Vec2 predict(const Vec2& m) const noexcept {
    if (method == Method::twist)
      return Vec2{twist.vx_m - twist.omega_rad * m.y, twist.vy_m + twist.omega_rad * m.x};
    return Vec2{cos_w * m.x - sin_w * m.y + rt.t_m.x - m.x,
                sin_w * m.x + cos_w * m.y + rt.t_m.y - m.y};
  }
};

// Displacements summed over the recent window, per mouse; `ok` is 0 for a
// mouse that was not a measurement in every step of the window.
struct WindowSums {
  const std::vector<Vec2>* d = nullptr;
  const std::vector<double>* path_m = nullptr;
  const std::vector<double>* timing_m = nullptr;
  const std::vector<std::uint8_t>* ok = nullptr;
};

class StepFitter {
 public:
  StepFitter(Method method, std::vector<Vec2> positions_m, std::vector<double> weights,
             std::vector<double> min_counts_per_m, const EstimatorOptions& options);

  struct Result {
    StepModel model;
    double threshold_m = 0.0;
    std::size_t fitted = 0;
  };

  // d: displacement per mouse; eligible: 1 when the mouse is a measurement;
  // timing_m: per mouse, how much of d may be misplaced in time (counts of
  // a first frame after a silence, which may have accrued anywhere in their
  // interval) — added to the step threshold, so a robot starting from rest
  // does not get its slow-polled mice rejected. outlier is filled per mouse.
  Result run(const std::vector<Vec2>& d, const std::vector<std::uint8_t>& eligible,
             const std::vector<double>& timing_m, const WindowSums& window,
             std::vector<std::uint8_t>& outlier);

 private:
  StepModel fit(Method method, const std::vector<Vec2>& d, const std::vector<int>& set, int skip);
  double threshold(const std::vector<Vec2>& d, const std::vector<double>* path,
                   const std::vector<int>& set);
  double deleted_residual_gain(const std::vector<int>& set, std::size_t j);
  void reject(Method method, const std::vector<Vec2>& d, std::vector<int>& set, double threshold_m,
              const std::vector<double>* timing_m, std::size_t& budget,
              std::vector<std::uint8_t>& outlier);

  // Everything of the twist fits over one set of mice (all of it, and each
  // leave-one-out) that depends on positions and weights only: the weighted
  // mean position, the centred positions, Σw|a|² and the deleted-residual
  // gains. The set is nearly always the same from step to step, so reject()
  // computes these once instead of 9 fits' and 8 gains' worth per step.
  // Measured (callgrind, 4 mice at 1 kHz, 1 ms steps): a step went from
  // 8,860 to 6,590 instructions (StepFitter::run 6,660 → 4,380). The data part is summed in the same order as fit_twist() does, so
  // the fits are bit-identical.
  struct TwistGeometry {
    double sw = 0.0, mx = 0.0, my = 0.0, saa = 0.0;
    bool rotation = false;  // saa > 1e-18 · sw, as fit_twist() decides
    std::size_t first = 0;  // members in member_: [first, first + count)
    std::size_t count = 0;
  };
  struct SetGeometry {
    std::vector<int> set;                 // the set it is for (empty: unused slot)
    std::vector<TwistGeometry> fits;      // [j]: without set[j]; [k]: all of the set
    std::vector<double> gain;             // [j]: deleted_residual_gain(set, j)
    struct Member {
      int mouse;
      double w, ax, ay;
    };
    std::vector<Member> members;
    std::uint64_t last_used = 0;
  };
  const SetGeometry& geometry(const std::vector<int>& set);
  static StepTwist fit_twist_with(const SetGeometry& g, const TwistGeometry& t, const std::vector<Vec2>& d);

  Method method_;
  std::vector<Vec2> pos_;
  std::vector<double> weight_;
  std::vector<double> c_min_;
  EstimatorOptions options_;
  // Scratch, sized once.
  std::vector<int> set_, wset_;
  std::vector<Vec2> p_, q_;
  std::vector<double> w_, len_;
  std::vector<Vec2> gain_pos_;  // deleted_residual_gain()'s others
  double noise_part_ = 0.0;  // quantisation + noise part of the last threshold()
  SetGeometry geometry_[2];  // the window's and the step's set, usually the same
  std::uint64_t geometry_clock_ = 0;
};

}  // namespace odomice::est
