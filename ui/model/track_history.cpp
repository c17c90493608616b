// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/track_history.hpp"

#include <algorithm>
#include <cmath>

#include "odomice/pose_csv.hpp"

namespace odomice::ui {
namespace {

// Sensor i in world coordinates: pose ⊕ m_i.
void sensor_in_world(const Pose2& pose, const Vec2& m, double& x, double& y) {
  const double c = std::cos(pose.phi_rad), s = std::sin(pose.phi_rad);
  x = pose.x_m + c * m.x - s * m.y;
  y = pose.y_m + s * m.x + c * m.y;
}

}  // namespace

void TrackHistory::reset(std::vector<MouseModel> mice) {
  mice_ = std::move(mice);
  const std::size_t k = mice_.size();
  for (auto* v : {&t_s_, &x_m_, &y_m_, &phi_rad_, &vx_m_, &vy_m_, &omega_rad_, &duration_s_,
                  &speed_m_s_, &turn_rate_rad_s_, &threshold_m_})
    v->clear();
  residual_m_.assign(k, {});
  outlier_.assign(k, {});
  health_.assign(k, {});
  sensor_speed_mps_.assign(k, {});
  coasted_.clear();
  coasted_steps_ = 0;
  tracks_.assign(k, PathDecimator(1e-3, 8));
  outliers_.clear();
  path_starts_.clear();
  pose_ = {};
  ++revision_;
  restart_path(/*at_origin=*/true);
}

// A new path from step size(): from the origin (a new run: the robot starts
// at (0, 0) before its first step), or from that step's pose (a pose reset).
void TrackHistory::restart_path(bool at_origin) {
  path_.clear();
  for (auto& t : tracks_) t.clear();
  path_starts_.push_back({t_s_.size(), at_origin});
  ++generation_;
  if (!at_origin) return;
  path_.append(0.0, 0.0);
  for (std::size_t i = 0; i < mice_.size(); ++i) {
    double x, y;
    sensor_in_world(Pose2{}, mice_[i].position_m, x, y);
    tracks_[i].append(x, y);
  }
}

void TrackHistory::append_path_point(std::size_t step) {
  const Pose2 pose{x_m_[step], y_m_[step], phi_rad_[step]};
  path_.append(pose.x_m, pose.y_m);
  for (std::size_t i = 0; i < mice_.size(); ++i) {
    double x, y;
    sensor_in_world(pose, mice_[i].position_m, x, y);
    tracks_[i].append(x, y);
  }
}

void TrackHistory::append(const StepBatch& batch) {
  const std::size_t k = mice_.size();
  if (batch.mouse_count != k) return;
  const std::vector<long> resets = batch.reset_positions();
  std::size_t next_reset = 0;
  auto resets_before = [&](std::size_t s) {
    for (; next_reset < resets.size() && resets[next_reset] <= long(s); ++next_reset) {
      outliers_.clear();  // marks belong to the path they were seen on
      restart_path(/*at_origin=*/false);
    }
  };
  for (std::size_t s = 0; s < batch.steps.size(); ++s) {
    resets_before(s);
    const StepRow& row = batch.steps[s];
    const std::size_t step = t_s_.size();
    t_s_.push_back(row.t_s);
    x_m_.push_back(row.pose.x_m);
    y_m_.push_back(row.pose.y_m);
    phi_rad_.push_back(row.pose.phi_rad);
    vx_m_.push_back(row.twist.vx_m);
    vy_m_.push_back(row.twist.vy_m);
    omega_rad_.push_back(row.twist.omega_rad);
    duration_s_.push_back(row.duration_s);
    const double dt = row.duration_s > 0 ? row.duration_s : 1.0;
    speed_m_s_.push_back(std::hypot(row.twist.vx_m, row.twist.vy_m) / dt);
    turn_rate_rad_s_.push_back(row.twist.omega_rad / dt);
    threshold_m_.push_back(row.threshold_m);
    coasted_.push_back(row.coasted ? 1 : 0);
    coasted_steps_ += row.coasted ? 1 : 0;
    pose_ = row.pose;
    append_path_point(step);
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t at = s * k + i;
      residual_m_[i].push_back(batch.residual_m[at]);
      outlier_[i].push_back(batch.outlier[at]);
      health_[i].push_back(batch.health[at]);
      // Hand-made batches may have no speeds (0: not known).
      sensor_speed_mps_[i].push_back(at < batch.sensor_speed_mps.size() ? batch.sensor_speed_mps[at] : 0.0);
      // Every outlier step: the status light shows each one, so does the path.
      if (batch.outlier[at]) {
        const PathDecimator& track = tracks_[i];
        outliers_.push_back({row.t_s, track.last_x_m(), track.last_y_m(), i, step});
      }
    }
  }
  // A reset no step followed yet (the worker's round ended right after it):
  // the next steps start the new path. Dropping it lost the restart.
  resets_before(batch.steps.size());
}

void TrackHistory::truncate(std::size_t n, std::size_t resets) {
  if (path_starts_.empty()) return;  // before reset()
  n = std::min(n, t_s_.size());
  if (n == t_s_.size() && resets == pose_resets()) return;
  ++revision_;
  for (auto* v : {&t_s_, &x_m_, &y_m_, &phi_rad_, &vx_m_, &vy_m_, &omega_rad_, &duration_s_,
                  &speed_m_s_, &turn_rate_rad_s_, &threshold_m_})
    v->resize(n);
  for (auto& r : residual_m_) r.resize(n);
  for (auto& o : outlier_) o.resize(n);
  for (auto& h : health_) h.resize(n);
  for (auto& v : sensor_speed_mps_) v.resize(n);
  coasted_.resize(n);
  coasted_steps_ = std::size_t(std::count(coasted_.begin(), coasted_.end(), std::uint8_t{1}));
  // Pose resets after the checkpoint never happened (the estimator resumes
  // from a state before them).
  bool drop_resets = false;
  while (path_starts_.size() > 1 && (path_starts_.size() - 1 > resets || path_starts_.back().step > n)) {
    path_starts_.pop_back();
    drop_resets = true;
  }
  const PathStart start = path_starts_.back();
  if (drop_resets) {
    // The path was cleared after n: rebuild it and its marks from its start (O(steps)).
    path_starts_.pop_back();
    restart_path(start.at_origin);
    path_starts_.back().step = start.step;
    outliers_.clear();
    for (std::size_t s = start.step; s < n; ++s) {
      append_path_point(s);
      for (std::size_t i = 0; i < mice_.size(); ++i)
        if (outlier_[i][s]) outliers_.push_back({t_s_[s], tracks_[i].last_x_m(), tracks_[i].last_y_m(), i, s});
    }
  } else {
    // Drop the points of steps >= n: exactly the path of the first n steps.
    const std::size_t points = n - start.step + (start.at_origin ? 1 : 0);
    const Pose2 last = n > start.step ? Pose2{x_m_[n - 1], y_m_[n - 1], phi_rad_[n - 1]} : Pose2{};
    path_.truncate(points, last.x_m, last.y_m);
    for (std::size_t i = 0; i < mice_.size(); ++i) {
      double x, y;
      sensor_in_world(last, mice_[i].position_m, x, y);
      tracks_[i].truncate(points, x, y);
    }
    ++generation_;
    outliers_.erase(std::remove_if(outliers_.begin(), outliers_.end(),
                                   [n](const OutlierMark& m) { return m.step >= n; }),
                    outliers_.end());
  }
  // Resets the checkpoint holds that no batch delivered: only ones exactly at
  // step n can be missing (StepBatch::merge keeps every earlier one).
  while (pose_resets() < resets) {
    outliers_.clear();
    restart_path(/*at_origin=*/false);
  }
  pose_ = n > 0 ? Pose2{x_m_[n - 1], y_m_[n - 1], phi_rad_[n - 1]} : Pose2{};
}

std::size_t TrackHistory::path_index_at(double t_s) const {
  if (path_starts_.empty()) return 0;  // before reset()
  const PathStart& start = path_starts_.back();
  const auto first = t_s_.begin() + long(start.step);
  const std::size_t step = std::size_t(std::lower_bound(first, t_s_.end(), t_s) - t_s_.begin());
  return step - start.step + (start.at_origin ? 1 : 0);
}

std::string TrackHistory::check() const {
  const std::size_t n = t_s_.size(), k = mice_.size();
  for (const auto* v : {&x_m_, &y_m_, &phi_rad_, &vx_m_, &vy_m_, &omega_rad_, &duration_s_, &speed_m_s_,
                        &turn_rate_rad_s_, &threshold_m_})
    if (v->size() != n) return "a per-step series has " + std::to_string(v->size()) + " of " + std::to_string(n) + " steps";
  if (coasted_.size() != n) return "the coasted series has " + std::to_string(coasted_.size()) + " of " + std::to_string(n) + " steps";
  if (residual_m_.size() != k || outlier_.size() != k || health_.size() != k || sensor_speed_mps_.size() != k ||
      tracks_.size() != k)
    return "per-mouse series for " + std::to_string(residual_m_.size()) + " of " + std::to_string(k) + " mice";
  for (std::size_t i = 0; i < k; ++i)
    if (residual_m_[i].size() != n || outlier_[i].size() != n || health_[i].size() != n ||
        sensor_speed_mps_[i].size() != n)
      return "mouse " + std::to_string(i) + "'s series are not " + std::to_string(n) + " steps long";
  for (std::size_t s = 1; s < n; ++s)
    if (!(t_s_[s] >= t_s_[s - 1])) return "time goes back at step " + std::to_string(s);
  if (path_starts_.empty()) return n == 0 ? std::string() : "steps but no path start";
  if (path_starts_.front().step != 0 || !path_starts_.front().at_origin) return "the first path start is not the run's";
  for (std::size_t r = 1; r < path_starts_.size(); ++r)
    if (path_starts_[r].step < path_starts_[r - 1].step || path_starts_[r].at_origin) return "path starts out of order";
  const PathStart& start = path_starts_.back();
  if (start.step > n) return "the path starts at step " + std::to_string(start.step) + " of " + std::to_string(n);
  const std::size_t points = n - start.step + (start.at_origin ? 1 : 0);
  if (path_.appended() != points)
    return "the path has " + std::to_string(path_.appended()) + " points for " + std::to_string(points);
  for (std::size_t i = 0; i < k; ++i)
    if (tracks_[i].appended() != points) return "mouse " + std::to_string(i) + "'s track has the wrong length";
  for (const OutlierMark& m : outliers_)
    if (m.step < start.step || m.step >= n || m.mouse >= k || !outlier_[m.mouse][m.step])
      return "an outlier mark at step " + std::to_string(m.step) + " that is not an outlier step of this path";
  return {};
}

double TrackHistory::last_residual_m(std::size_t mouse) const {
  const auto& r = residual_m_[mouse];
  return r.empty() ? 0.0 : r.back();
}

double TrackHistory::last_sensor_speed_mps(std::size_t mouse) const {
  const auto& v = sensor_speed_mps_[mouse];
  return v.empty() ? 0.0 : v.back();
}

bool TrackHistory::write_csv(std::FILE* out) const {
  const std::size_t k = mice_.size();
  PoseCsvWriter csv(out, k);
  csv.write_header();
  Step step;
  step.residual_m.resize(k);
  step.outlier.resize(k);
  step.health.resize(k);
  for (std::size_t s = 0; s < t_s_.size(); ++s) {
    step.t_s = t_s_[s];
    step.pose = {x_m_[s], y_m_[s], phi_rad_[s]};
    step.twist = {vx_m_[s], vy_m_[s], omega_rad_[s]};
    step.duration_s = duration_s_[s];
    step.threshold_m = threshold_m_[s];
    for (std::size_t i = 0; i < k; ++i) {
      step.residual_m[i] = residual_m_[i][s];
      step.outlier[i] = outlier_[i][s];
      step.health[i] = health_[i][s];
    }
    step.coasted = coasted_[s] != 0;
    csv.write(step);
  }
  return !csv.failed();
}

}  // namespace odomice::ui
