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
#pragma once

#include <cstddef>
#include <vector>

namespace odomice::ui {

class PathDecimator {
 public:
  struct Level {
    double tolerance_m = 0.0;
    std::vector<double> x_m, y_m;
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

  std::size_t appended() const { return appended_; }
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

 private:
  std::vector<Level> levels_;
  std::size_t appended_ = 0;
  double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace odomice::ui
