// SPDX-License-Identifier: GPL-3.0-or-later
// TrackHistory: everything the views draw, accumulated on the GUI thread
// from drained StepBatches. Time series cover the whole run; the path (and
// each mouse's sensor track in world coordinates) restarts at a pose reset.
// Paths are kept as PathDecimator levels, the time series in full (QCPGraph
// samples those adaptively itself). Every outlier step of every mouse is
// kept as a mark (the path view thins them per pixel, not per episode).
// truncate(n) goes back to the first n steps — what a backward seek that
// resumes from an estimator checkpoint needs — exactly as if only those
// steps had been appended.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "odomice/estimator.hpp"
#include "odomice/mouse_model.hpp"
#include "model/path_decimator.hpp"
#include "model/step_batch.hpp"

namespace odomice::ui {

struct OutlierMark {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0;  // where the sensor was, world frame
  std::size_t mouse = 0;
  std::size_t step = 0;         // index into the history's steps
};

class TrackHistory {
 public:
  void reset(std::vector<MouseModel> mice);
  void append(const StepBatch& batch);
  // Keeps the first n steps and the first `resets` pose resets (the state an
  // estimator checkpoint was taken in); forgets the rest.
  void truncate(std::size_t n, std::size_t resets);
  std::size_t pose_resets() const { return path_starts_.empty() ? 0 : path_starts_.size() - 1; }

  std::size_t size() const { return t_s_.size(); }
  std::size_t mouse_count() const { return mice_.size(); }
  const std::vector<MouseModel>& mice() const { return mice_; }

  // Per step (whole run).
  const std::vector<double>& t_s() const { return t_s_; }
  const std::vector<double>& speed_m_s() const { return speed_m_s_; }
  const std::vector<double>& turn_rate_rad_s() const { return turn_rate_rad_s_; }
  const std::vector<double>& threshold_m() const { return threshold_m_; }
  const std::vector<double>& duration_s() const { return duration_s_; }
  const std::vector<std::uint8_t>& coasted() const { return coasted_; }  // 1: no mouse trusted
  const std::vector<double>& residual_m(std::size_t mouse) const { return residual_m_[mouse]; }
  const std::vector<MouseHealth>& health_series(std::size_t mouse) const { return health_[mouse]; }
  // The speed of the mouse's sensor over the floor the step's motion
  // implies, m/s; mice()[mouse].max_speed_mps is the limit it is held to.
  const std::vector<double>& sensor_speed_mps(std::size_t mouse) const { return sensor_speed_mps_[mouse]; }

  // Since the last pose reset.
  const PathDecimator& path() const { return path_; }
  const PathDecimator& mouse_track(std::size_t mouse) const { return tracks_[mouse]; }
  const std::vector<OutlierMark>& outliers() const { return outliers_; }  // one per outlier step and mouse
  // The first path / mouse-track point (PathDecimator append index) at or
  // after stream time t_s: where a recent-window track starts.
  std::size_t path_index_at(double t_s) const;
  std::size_t path_generation() const { return generation_; }  // +1 per pose reset and truncation
  // +1 whenever steps are taken away (reset, truncate): a view that copies
  // only the steps appended since its last look must start over.
  std::size_t revision() const { return revision_; }
  // Empty when every invariant the views rely on holds (per-step series of
  // equal length, path starts within the steps, the path and tracks holding
  // one point per step since the last start, marks on those steps, times
  // non-decreasing), else what is broken. O(steps): for tests.
  std::string check() const;

  Pose2 pose() const { return pose_; }
  MouseHealth health(std::size_t mouse) const {
    return health_[mouse].empty() ? MouseHealth::ok : health_[mouse].back();
  }
  double last_residual_m(std::size_t mouse) const;
  double last_sensor_speed_mps(std::size_t mouse) const;
  double last_threshold_m() const { return threshold_m_.empty() ? 0.0 : threshold_m_.back(); }
  bool last_coasted() const { return !coasted_.empty() && coasted_.back() != 0; }
  // Coasted steps in the history (a count that a truncation lowers too).
  std::size_t coasted_steps() const { return coasted_steps_; }

  // Writes the whole run as a pose CSV (docs/design.md#pose-csv, PoseCsvWriter columns).
  bool write_csv(std::FILE* out) const;

 private:
  void append_path_point(std::size_t step);
  void restart_path(bool at_origin);

  std::vector<MouseModel> mice_;
  std::vector<double> t_s_, x_m_, y_m_, phi_rad_, vx_m_, vy_m_, omega_rad_, duration_s_;
  std::vector<double> speed_m_s_, turn_rate_rad_s_, threshold_m_;
  std::vector<std::vector<double>> residual_m_;
  std::vector<std::vector<std::uint8_t>> outlier_;
  std::vector<std::vector<MouseHealth>> health_;  // per mouse, per step
  std::vector<std::vector<double>> sensor_speed_mps_;  // per mouse, per step
  std::vector<std::uint8_t> coasted_;
  std::size_t coasted_steps_ = 0;
  // Path restarts: the step a path (and the tracks) begin at, and whether it
  // starts with the origin point (a new run) or the step's pose (a pose reset).
  struct PathStart {
    std::size_t step = 0;
    bool at_origin = true;
  };
  std::vector<PathStart> path_starts_;
  PathDecimator path_;
  std::vector<PathDecimator> tracks_;
  std::vector<OutlierMark> outliers_;
  std::size_t generation_ = 0;
  std::size_t revision_ = 0;
  Pose2 pose_;
};

}  // namespace odomice::ui
