// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/path_decimator.hpp"

#include <algorithm>
#include <cmath>

namespace odomice::ui {

PathDecimator::PathDecimator(double base_tolerance_m, std::size_t levels) : levels_(levels) {
  double tol = base_tolerance_m;
  for (auto& level : levels_) {
    level.tolerance_m = tol;
    tol *= 2.0;
  }
}

void PathDecimator::clear() {
  for (auto& level : levels_) {
    level.x_m.clear();
    level.y_m.clear();
    level.index.clear();
  }
  appended_ = 0;
  ++rewrites_;
}

void PathDecimator::truncate(std::size_t n, double last_x_m, double last_y_m) {
  if (n >= appended_) return;
  for (auto& level : levels_) {
    const auto keep = std::size_t(std::lower_bound(level.index.begin(), level.index.end(), n) - level.index.begin());
    level.x_m.resize(keep);
    level.y_m.resize(keep);
    level.index.resize(keep);
  }
  appended_ = n;
  ++rewrites_;
  last_x_ = last_x_m;
  last_y_ = last_y_m;
}

void PathDecimator::append(double x_m, double y_m) {
  for (auto& level : levels_) {
    if (!level.x_m.empty()) {
      const double dx = x_m - level.x_m.back(), dy = y_m - level.y_m.back();
      // Level k+1 decimates the points level k keeps (a point level k drops
      // is not offered to coarser levels), so appending stays O(levels) and
      // level k lies within Σ_j<=k tolerance_j < 2 · tolerance_k of the path.
      if (dx * dx + dy * dy < level.tolerance_m * level.tolerance_m) break;
    }
    level.x_m.push_back(x_m);
    level.y_m.push_back(y_m);
    level.index.push_back(std::uint32_t(appended_));
  }
  last_x_ = x_m;
  last_y_ = y_m;
  ++appended_;
}

const PathDecimator::Level& PathDecimator::level_for(double m_per_px, double max_px) const {
  const double budget = m_per_px * max_px;
  const Level* best = &levels_.front();
  for (const auto& level : levels_) {
    if (level.tolerance_m > budget) break;
    best = &level;
  }
  return *best;
}

void PathDecimator::points(double m_per_px, std::vector<double>& x_m, std::vector<double>& y_m,
                           double max_px) const {
  points_since(0, m_per_px, x_m, y_m, max_px);
}

void PathDecimator::points_since(std::size_t first_index, double m_per_px, std::vector<double>& x_m,
                                 std::vector<double>& y_m, double max_px) const {
  const Level& level = level_for(m_per_px, max_px);
  const auto from = std::lower_bound(level.index.begin(), level.index.end(), first_index) - level.index.begin();
  x_m.assign(level.x_m.begin() + from, level.x_m.end());
  y_m.assign(level.y_m.begin() + from, level.y_m.end());
  if (appended_ > 0 && (x_m.empty() || x_m.back() != last_x_ || y_m.back() != last_y_)) {
    x_m.push_back(last_x_);
    y_m.push_back(last_y_);
  }
}

}  // namespace odomice::ui
