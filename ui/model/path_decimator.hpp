// SPDX-License-Identifier: GPL-3.0-or-later
// PathDecimator: a polyline kept at several levels of detail, built as points
// arrive, so a view can draw an hour-long path with about one point per
// pixel (QCPCurve has no adaptive sampling: it would draw every point).
//
// Level k keeps a point when it lies at least tolerance_k = base · 2^k from
// the last point kept at that level, among the points level k−1 kept
// (min-distance decimation of the finer level; level k stays within
// 2 · tolerance_k of the original path).
// Appending is O(levels); nothing is ever recomputed. points(m_per_px) picks
// the coarsest level whose tolerance is at most `max_px` pixels and ends it
// with the newest point, so the drawn path always reaches the robot.
// Each kept point remembers its append index: a view can draw only the
// points since index i (a mouse's recent track), and truncate(n) forgets
// the points from index n on in O(levels · log n) — exactly the state after
// appending only the first n (a level's choices depend only on earlier points).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace odomice::ui {

class PathDecimator {
 public:
  struct Level {
    double tolerance_m = 0.0;
    std::vector<double> x_m, y_m;
    std::vector<std::uint32_t> index;  // append index of each kept point
  };

  // What views draw with: a level of at most 2 px (on real curves the chord
  // error of 2 px steps is far below a pixel: L²/8R), and long paths with a
  // 1 px pen — see tests/bench/bench_gui_replot.cpp for the numbers.
  static constexpr double kDrawTolerancePx = 2.0;
  static constexpr double kLongPathPenPx = 1.0;
  static constexpr std::size_t kLongPathPoints = 20000;

  explicit PathDecimator(double base_tolerance_m = 0.25e-3, std::size_t levels = 10);

  void clear();
  void append(double x_m, double y_m);
  // Keeps the first n appended points; (last_x_m, last_y_m) is point n − 1.
  void truncate(std::size_t n, double last_x_m, double last_y_m);

  std::size_t appended() const { return appended_; }
  // +1 whenever kept points are taken away (clear, truncate): a view that
  // copies only the points appended since its last look must start over.
  std::uint64_t rewrites() const { return rewrites_; }
  bool empty() const { return appended_ == 0; }
  double last_x_m() const { return last_x_; }
  double last_y_m() const { return last_y_; }

  // The level to draw at `m_per_px` metres per pixel: coarsest with
  // tolerance <= max_px pixels (the finest when even that is too coarse).
  const Level& level_for(double m_per_px, double max_px = 1.0) const;
  const Level& level(std::size_t k) const { return levels_[k]; }
  std::size_t level_count() const { return levels_.size(); }

  // Copies the chosen level plus the newest point (when not already kept).
  void points(double m_per_px, std::vector<double>& x_m, std::vector<double>& y_m,
              double max_px = 1.0) const;
  // The same, from the first kept point with append index >= first_index.
  void points_since(std::size_t first_index, double m_per_px, std::vector<double>& x_m,
                    std::vector<double>& y_m, double max_px = 1.0) const;

 private:
  std::vector<Level> levels_;
  std::size_t appended_ = 0;
  std::uint64_t rewrites_ = 0;
  double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace odomice::ui
