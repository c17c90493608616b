// TrackHistory: everything the views draw, accumulated on the GUI thread
// from drained StepBatches. Time series cover the whole run; the path (and
// each mouse's sensor track in world coordinates) restarts at a pose reset.
// Paths are kept as PathDecimator levels, the time series in full (QCPGraph
// samples those adaptively itself).
#pragma once

#include <cstddef>
#include <cstdio>
#include <vector>

#include "odomice/estimator.hpp"
#include "odomice/mouse_model.hpp"
#include "path_decimator.hpp"
#include "step_batch.hpp"

namespace odomice::ui {

struct OutlierMark {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0;  // where the sensor was, world frame
  std::size_t mouse = 0;
};

class TrackHistory {
 public:
  void reset(std::vector<MouseModel> mice);
  void append(const StepBatch& batch);

  std::size_t size() const { return t_s_.size(); }
  std::size_t mouse_count() const { return mice_.size(); }
  const std::vector<MouseModel>& mice() const { return mice_; }

  // Per step (whole run).
  const std::vector<double>& t_s() const { return t_s_; }
  const std::vector<double>& speed_m_s() const { return speed_m_s_; }
  const std::vector<double>& turn_rate_rad_s() const { return turn_rate_rad_s_; }
  const std::vector<double>& threshold_m() const { return threshold_m_; }
  const std::vector<double>& residual_m(std::size_t mouse) const { return residual_m_[mouse]; }

  // Since the last pose reset.
  const PathDecimator& path() const { return path_; }
  const PathDecimator& mouse_track(std::size_t mouse) const { return tracks_[mouse]; }
  const std::vector<OutlierMark>& outliers() const { return outliers_; }
  std::size_t path_generation() const { return generation_; }  // +1 per pose reset

  Pose2 pose() const { return pose_; }
  MouseHealth health(std::size_t mouse) const { return health_[mouse]; }
  double last_residual_m(std::size_t mouse) const;

  // Writes the whole run as a pose CSV (DESIGN.md §5, PoseCsvWriter columns).
  bool write_csv(std::FILE* out) const;

 private:
  std::vector<MouseModel> mice_;
  std::vector<double> t_s_, x_m_, y_m_, phi_rad_, vx_m_, vy_m_, omega_rad_, duration_s_;
  std::vector<double> speed_m_s_, turn_rate_rad_s_, threshold_m_;
  std::vector<std::vector<double>> residual_m_;
  std::vector<std::vector<std::uint8_t>> outlier_;
  std::vector<MouseHealth> health_;
  PathDecimator path_;
  std::vector<PathDecimator> tracks_;
  std::vector<OutlierMark> outliers_;
  std::size_t generation_ = 0;
  Pose2 pose_;
};

}  // namespace odomice::ui
