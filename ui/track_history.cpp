#include "track_history.hpp"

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
  health_.assign(k, MouseHealth::ok);
  tracks_.assign(k, PathDecimator(1e-3, 8));
  outliers_.clear();
  path_.clear();
  pose_ = {};
  path_.append(0.0, 0.0);
  for (std::size_t i = 0; i < k; ++i) {
    double x, y;
    sensor_in_world(pose_, mice_[i].position_m, x, y);
    tracks_[i].append(x, y);
  }
  ++generation_;
}

void TrackHistory::append(const StepBatch& batch) {
  const std::size_t k = mice_.size();
  if (batch.mouse_count != k) return;
  for (std::size_t s = 0; s < batch.steps.size(); ++s) {
    if (long(s) == batch.reset_at) {
      path_.clear();
      for (auto& t : tracks_) t.clear();
      outliers_.clear();
      ++generation_;
    }
    const StepRow& row = batch.steps[s];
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
    pose_ = row.pose;
    path_.append(row.pose.x_m, row.pose.y_m);
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t at = s * k + i;
      residual_m_[i].push_back(batch.residual_m[at]);
      outlier_[i].push_back(batch.outlier[at]);
      health_[i] = batch.health[at];
      double x, y;
      sensor_in_world(row.pose, mice_[i].position_m, x, y);
      tracks_[i].append(x, y);
      // One mark per outlier episode (its first step), not one per step.
      const bool was = outlier_[i].size() > 1 && outlier_[i][outlier_[i].size() - 2];
      if (batch.outlier[at] && !was) outliers_.push_back({row.t_s, x, y, i});
    }
  }
}

double TrackHistory::last_residual_m(std::size_t mouse) const {
  const auto& r = residual_m_[mouse];
  return r.empty() ? 0.0 : r.back();
}

bool TrackHistory::write_csv(std::FILE* out) const {
  const std::size_t k = mice_.size();
  PoseCsvWriter csv(out, k);
  csv.write_header();
  Step step;
  step.residual_m.resize(k);
  step.outlier.resize(k);
  for (std::size_t s = 0; s < t_s_.size(); ++s) {
    step.t_s = t_s_[s];
    step.pose = {x_m_[s], y_m_[s], phi_rad_[s]};
    step.twist = {vx_m_[s], vy_m_[s], omega_rad_[s]};
    step.duration_s = duration_s_[s];
    step.threshold_m = threshold_m_[s];
    for (std::size_t i = 0; i < k; ++i) {
      step.residual_m[i] = residual_m_[i][s];
      step.outlier[i] = outlier_[i][s];
    }
    csv.write(step);
  }
  return !csv.failed();
}

}  // namespace odomice::ui
