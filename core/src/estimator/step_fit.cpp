// SPDX-License-Identifier: MIT
#include "step_fit.hpp"

#include <algorithm>
#include <cmath>

namespace odomice::est {

StepFitter::StepFitter(Method method, std::vector<Vec2> positions_m, std::vector<double> weights,
                       std::vector<double> min_counts_per_m, const EstimatorOptions& options)
    : method_(method),
      pos_(std::move(positions_m)),
      weight_(std::move(weights)),
      c_min_(std::move(min_counts_per_m)),
      options_(options) {
  const std::size_t n = pos_.size();
  set_.reserve(n);
  wset_.reserve(n);
  p_.resize(n);
  q_.resize(n);
  w_.resize(n);
  len_.resize(n);
  gain_pos_.resize(n);
}

StepModel StepFitter::fit(Method method, const std::vector<Vec2>& d, const std::vector<int>& set,
                          int skip) {
  std::size_t k = 0;
  for (std::size_t s = 0; s < set.size(); ++s) {
    if (static_cast<int>(s) == skip) continue;
    const int i = set[s];
    p_[k] = pos_[i];
    if (method == Method::twist) {
      q_[k] = d[i];
      w_[k] = weight_[i];
    } else {
      q_[k] = Vec2{pos_[i].x + d[i].x, pos_[i].y + d[i].y};  // P = m, Q = m + d
    }
    ++k;
  }
  StepModel m;
  m.method = method;
  if (method == Method::twist) {
    m.twist = fit_twist(p_.data(), q_.data(), w_.data(), k);
  } else {
    m.rt = fit_point_pairs(p_.data(), q_.data(), k);
    m.cos_w = std::cos(m.rt.omega_rad);
    m.sin_w = std::sin(m.rt.omega_rad);
  }
  return m;
}

const StepFitter::SetGeometry& StepFitter::geometry(const std::vector<int>& set) {
  ++geometry_clock_;
  for (SetGeometry& g : geometry_) {
    if (g.set == set && !g.fits.empty()) {
      g.last_used = geometry_clock_;
      return g;
    }
  }
  SetGeometry& g = geometry_[0].last_used <= geometry_[1].last_used ? geometry_[0] : geometry_[1];
  g.last_used = geometry_clock_;
  g.set = set;  // capacity reserved below: no allocation once warm
  const std::size_t k = set.size();
  g.fits.resize(k + 1);
  g.gain.resize(k);
  g.members.clear();
  g.members.reserve(k * (k + 1));
  for (std::size_t skip = 0; skip <= k; ++skip) {
    // As fit_twist() over the members in set order, skip left out.
    TwistGeometry& t = g.fits[skip];
    t = TwistGeometry{};
    t.first = g.members.size();
    for (std::size_t s = 0; s < k; ++s) {
      if (s == skip) continue;
      const double wi = weight_[set[s]];
      t.sw += wi;
      t.mx += wi * pos_[set[s]].x;
      t.my += wi * pos_[set[s]].y;
    }
    if (t.sw > 0.0) {
      t.mx /= t.sw;
      t.my /= t.sw;
    }
    for (std::size_t s = 0; s < k; ++s) {
      if (s == skip) continue;
      const double wi = weight_[set[s]];
      const double ax = pos_[set[s]].x - t.mx, ay = pos_[set[s]].y - t.my;
      t.saa += wi * (ax * ax + ay * ay);
      g.members.push_back(SetGeometry::Member{set[s], wi, ax, ay});
    }
    t.count = g.members.size() - t.first;
    t.rotation = t.saa > 1e-18 * t.sw;
    if (skip < k) g.gain[skip] = deleted_residual_gain(set, skip);
  }
  return g;
}

StepTwist StepFitter::fit_twist_with(const SetGeometry& g, const TwistGeometry& t, const std::vector<Vec2>& d) {
  // fit_twist()'s arithmetic, in its order, with the position-only sums cached.
  if (!(t.sw > 0.0)) return {};
  const SetGeometry::Member* mb = g.members.data() + t.first;
  double dx = 0.0, dy = 0.0;
  for (std::size_t i = 0; i < t.count; ++i) {
    dx += mb[i].w * d[mb[i].mouse].x;
    dy += mb[i].w * d[mb[i].mouse].y;
  }
  dx /= t.sw;
  dy /= t.sw;
  double sae = 0.0;
  for (std::size_t i = 0; i < t.count; ++i) {
    const double ex = d[mb[i].mouse].x - dx, ey = d[mb[i].mouse].y - dy;
    sae += mb[i].w * (mb[i].ax * ey - mb[i].ay * ex);
  }
  const double omega = t.rotation ? sae / t.saa : 0.0;
  return StepTwist{dx + omega * t.my, dy - omega * t.mx, omega};
}

namespace {
// hypot(ex, ey) <= limit, the way the step tests decide it, but without the
// ~53-instruction hypot() when the answer is clear: hypot is within 1 ulp of
// sqrt(ex² + ey²), and the squares here within a few ulp, far inside the
// 1e-9 margin. Near the limit, at magnitudes where squares under- or
// overflow, or with a NaN, hypot() decides. Saves ~8 hypot calls per step.
bool within(double ex, double ey, double limit) {
  const double r2 = ex * ex + ey * ey;
  if (limit > 1e-100 && limit < 1e100 && r2 < limit * limit * (1.0 - 1e-9)) return true;
  return std::hypot(ex, ey) <= limit;
}

// Median of the first k values (reorders them).
double median(std::vector<double>& v, std::size_t k) {
  if (k <= 8) {
    // An insertion sort of a few values (the usual 3-4 mice): the same
    // median, ~160 → ~50 instructions per call (callgrind), 3 calls per step.
    for (std::size_t i = 1; i < k; ++i)
      for (std::size_t j = i; j > 0 && v[j] < v[j - 1]; --j) std::swap(v[j], v[j - 1]);
    return k % 2 == 0 ? 0.5 * (v[k / 2] + v[k / 2 - 1]) : v[k / 2];
  }
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k / 2),
                   v.begin() + static_cast<std::ptrdiff_t>(k));
  double m = v[k / 2];
  if (k % 2 == 0)
    m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k / 2)));
  return m;
}
}  // namespace

double StepFitter::threshold(const std::vector<Vec2>& d, const std::vector<double>* path,
                             const std::vector<int>& set) {
  // See EstimatorOptions: quantisation, resolution spread, count noise, on
  // median displacements (a faulty mouse cannot inflate them).
  const std::size_t k = set.size();
  if (k == 0) return 0.0;
  double c_min = c_min_[set[0]];
  for (std::size_t s = 0; s < k; ++s) {
    len_[s] = std::hypot(d[set[s]].x, d[set[s]].y);
    c_min = std::min(c_min, c_min_[set[s]]);
  }
  const double l = median(len_, k);
  double l_path = l;
  if (path) {
    for (std::size_t s = 0; s < k; ++s) len_[s] = (*path)[set[s]];
    l_path = median(len_, k);
  }
  noise_part_ = options_.outlier_min_counts / c_min +
                4.0 * options_.count_noise_m_per_sqrt_m * std::sqrt(l_path * 1.0 /* m */);
  return options_.outlier_fraction * l + noise_part_;
}

double deleted_residual_gain(const Vec2* others_m, std::size_t k, const Vec2& mouse_m) noexcept {
  // A deleted residual is the mouse's own error minus the others' fit
  // extrapolated to it: its std-dev is σ·sqrt(1 + 1/k' + |m_j − m̄'|² / Σ'|m − m̄'|²)
  // (the prediction variance of the linear fit over the k' others). Far
  // from the others, the same noise gives a larger deleted residual.
  double mx = 0.0, my = 0.0;
  for (std::size_t s = 0; s < k; ++s) {
    mx += others_m[s].x;
    my += others_m[s].y;
  }
  mx /= static_cast<double>(k);
  my /= static_cast<double>(k);
  double saa = 0.0;
  for (std::size_t s = 0; s < k; ++s)
    saa += (others_m[s].x - mx) * (others_m[s].x - mx) + (others_m[s].y - my) * (others_m[s].y - my);
  const double ax = mouse_m.x - mx, ay = mouse_m.y - my;
  const double lever = saa > 1e-18 ? (ax * ax + ay * ay) / saa : 0.0;
  return std::sqrt(1.0 + 1.0 / static_cast<double>(k) + lever);
}

double StepFitter::deleted_residual_gain(const std::vector<int>& set, std::size_t j) {
  std::size_t k = 0;
  for (std::size_t s = 0; s < set.size(); ++s)
    if (s != j) gain_pos_[k++] = pos_[set[s]];
  return est::deleted_residual_gain(gain_pos_.data(), k, pos_[set[j]]);
}

void StepFitter::reject(Method method, const std::vector<Vec2>& d, std::vector<int>& set,
                        double threshold_m, const std::vector<double>* timing_m,
                        std::size_t& budget, std::vector<std::uint8_t>& outlier) {
  const double noise_part = noise_part_;  // of the threshold() just computed
  while (budget > 0 && set.size() >= 3) {
    int best = -1;
    double best_ssr = 0.0;
    const SetGeometry& g = geometry(set);
    for (std::size_t j = 0; j < set.size(); ++j) {
      StepModel mj;
      if (method == Method::twist)
        mj.twist = fit_twist_with(g, g.fits[j], d);
      else
        mj = fit(method, d, set, static_cast<int>(j));
      const Vec2 pj = mj.predict(pos_[set[j]]);
      const double gain = g.gain[j];
      double slack = 0.0;  // timing uncertainty: the mouse's own, and the others' extrapolated
      if (timing_m) {
        double others = 0.0;
        for (std::size_t s = 0; s < set.size(); ++s)
          if (s != j) others = std::max(others, (*timing_m)[set[s]]);
        slack = (*timing_m)[set[j]] + gain * others;
      }
      // Quantisation and noise of the others add up in the extrapolation
      // (gain); the resolution spread is a fraction of the motion either way.
      if (within(d[set[j]].x - pj.x, d[set[j]].y - pj.y, threshold_m + (gain - 1.0) * noise_part + slack))
        continue;  // the deleted residual is within the threshold
      double ssr = 0.0;
      for (std::size_t s = 0; s < set.size(); ++s) {
        if (s == j) continue;
        const Vec2 ps = mj.predict(pos_[set[s]]);
        const double ex = d[set[s]].x - ps.x, ey = d[set[s]].y - ps.y;
        ssr += ex * ex + ey * ey;
      }
      if (best < 0 || ssr < best_ssr) {
        best = static_cast<int>(j);
        best_ssr = ssr;
      }
    }
    if (best < 0) return;  // everyone agrees with the others within the threshold
    outlier[set[best]] = 1;
    set.erase(set.begin() + best);
    --budget;
  }
}

StepFitter::Result StepFitter::run(const std::vector<Vec2>& d,
                                   const std::vector<std::uint8_t>& eligible,
                                   const std::vector<double>& timing_m, const WindowSums& window,
                                   std::vector<std::uint8_t>& outlier) {
  set_.clear();
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    outlier[i] = 0;
    if (eligible[i]) set_.push_back(static_cast<int>(i));
  }
  Result r;
  r.threshold_m = threshold(d, nullptr, set_);
  if (options_.reject_outliers && set_.size() >= 3) {
    std::size_t budget = (set_.size() - 1) / 2;
    if (window.d) {
      wset_.clear();
      for (int i : set_)
        if ((*window.ok)[i]) wset_.push_back(i);
      if (wset_.size() >= 3) {
        reject(Method::twist, *window.d, wset_, threshold(*window.d, window.path_m, wset_), window.timing_m,
               budget, outlier);
        std::erase_if(set_, [&](int i) { return outlier[i] != 0; });
      }
    }
    reject(method_, d, set_, r.threshold_m, &timing_m, budget, outlier);
  }
  if (method_ == Method::twist && set_.size() >= 3) {
    const SetGeometry& g = geometry(set_);
    r.model.twist = fit_twist_with(g, g.fits[set_.size()], d);
  } else {
    r.model = fit(method_, d, set_, -1);
  }
  r.fitted = set_.size();
  return r;
}

}  // namespace odomice::est
