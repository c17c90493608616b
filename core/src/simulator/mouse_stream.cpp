// SPDX-License-Identifier: MIT
#include "mouse_stream.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "seeds.hpp"

namespace odomice::sim {
namespace {

// Jitter is clamped so a mouse's reports never swap order.
constexpr double kMaxJitterPeriods = 0.45;

}  // namespace

MouseStream::MouseStream(const SimulatedMouse& mouse, double surface_scale,
                         const Trajectory& trajectory, bool count_noise, std::uint64_t seed,
                         DeviceIndex index, MouseFaultPlan faults)
    : segments_(trajectory.segments()),
      index_(index),
      period_s_(1.0 / mouse.poll_hz),
      jitter_s_(mouse.jitter_us * 1e-6),
      t_end_us_(static_cast<std::int64_t>(std::llround(trajectory.t_end_s() * 1e6))),
      count_noise_(count_noise && mouse.noise_fraction > 0.0),
      dropout_probability_(mouse.dropout_probability),
      faults_(std::move(faults)),
      has_faults_(!faults_.empty()),
      max_speed_mps_(mouse.max_speed_mps),
      patches_(faults_.patches.size()),
      timing_rng_(mouse_seed(seed, index, SeedPurpose::timing)),
      noise_rng_(mouse_seed(seed, index, SeedPurpose::noise)),
      dropout_rng_(mouse_seed(seed, index, SeedPurpose::dropout)) {
  const MouseModel& m = mouse.truth;
  const double gain = surface_scale * mouse.scale_error;
  // Per segment, the counts are linear in its progress s: the sensor moves
  // by s·((vx, vy) + ω·J·m) in the robot frame.
  counts_.reserve(segments_.size());
  double cx = 0.0, cy = 0.0, path = 0.0;
  for (const Segment& seg : segments_) {
    const StepTwist& u = seg.direction;
    const Vec2 d{u.vx_m - u.omega_rad * m.position_m.y, u.vy_m + u.omega_rad * m.position_m.x};
    const Vec2 c = m.counts_for(d);
    SegmentCounts sc{cx, cy, gain * c.x, gain * c.y, path, std::hypot(d.x, d.y)};
    counts_.push_back(sc);
    cx += sc.rate_x * seg.profile.length;
    cy += sc.rate_y * seg.profile.length;
    path += sc.path_rate_m * seg.profile.length;
  }
  // Path noise in metres, expressed in this mouse's counts along each axis.
  // noise_gain last: × 1.0 leaves the product bit for bit what it was.
  noise_x_per_sqrt_m_ = mouse.noise_fraction * gain * m.counts_per_m.x * mouse.noise_gain;
  noise_y_per_sqrt_m_ = mouse.noise_fraction * gain * m.counts_per_m.y * mouse.noise_gain;

  phase_s_ = period_s_ * uniform_(timing_rng_);
  t_first_s_ = trajectory.t_start_s() + phase_s_;
  if (segments_.empty()) return;  // nothing to drive: the mouse is done (kDone)
  schedule_next();
}

void MouseStream::schedule_next() {
  ++poll_;
  double t = t_first_s_ + static_cast<double>(poll_) * period_s_;  // no drift
  if (jitter_s_ > 0.0) {
    const double limit = kMaxJitterPeriods * period_s_;
    t += std::clamp(jitter_s_ * timing_gauss_(timing_rng_), -limit, limit);
  }
  const auto t_us = static_cast<std::int64_t>(std::llround(t * 1e6));
  next_t_us_ = t_us > t_end_us_ ? kDone : t_us;
}

double MouseStream::tracked_fraction(std::int64_t t_us, const Segment& seg, const SegmentCounts& sc,
                                     double t_s, bool& lost_track) {
  lost_track = lifted_.contains(faults_.lifted, t_us);
  if (lost_track) return 0.0;
  double fraction = 1.0;
  if (over_speed_.contains(faults_.over_speed, t_us)) {
    // Past the limit (the plan's exact crossing, so the truth agrees to the
    // µs): no tracking at all. Below it, the per-poll sensor speed (the
    // trapezoid's at the stamp) sets the under-read.
    const TimeInterval& lost = faults_.past_limit[over_speed_.index()];
    if (t_us >= lost.begin_us && t_us < lost.end_us) {
      lost_track = true;
      return 0.0;
    }
    const double ratio = sc.path_rate_m * seg.profile.speed_at(t_s - seg.t_start_s) / max_speed_mps_;
    fraction = 1.0 - kUnderReadAtLimit * std::clamp(ratio - kUnderReadFrom, 0.0, 1.0 - kUnderReadFrom) /
                         (1.0 - kUnderReadFrom);
  }
  for (std::size_t p = 0; p < patches_.size(); ++p)
    if (patches_[p].contains(faults_.patches[p].inside, t_us)) fraction *= faults_.patches[p].scale;
  return fraction;
}

bool MouseStream::poll(Frame& out) {
  const std::int64_t t_us = next_t_us_;
  const double t = static_cast<double>(t_us) * 1e-6;
  while (segment_ + 1 < segments_.size() && t >= segments_[segment_ + 1].t_start_s) ++segment_;
  const Segment& seg = segments_[segment_];
  const SegmentCounts& sc = counts_[segment_];
  const double s = seg.profile.progress_at(t - seg.t_start_s);

  if (count_noise_) {
    const double path = sc.base_path_m + s * sc.path_rate_m;
    const double step_m = path - last_path_m_;
    if (step_m > 0.0) {
      const double root = std::sqrt(step_m);  // variance ∝ path: a random walk
      noise_x_ += noise_x_per_sqrt_m_ * root * noise_gauss_(noise_rng_);
      noise_y_ += noise_y_per_sqrt_m_ * root * noise_gauss_(noise_rng_);
      last_path_m_ = path;
    }
  }
  const double ideal_x = sc.base_x + s * sc.rate_x, ideal_y = sc.base_y + s * sc.rate_y;
  bool lost_track = false, stalled = false;
  if (has_faults_) {
    const double fraction = tracked_fraction(t_us, seg, sc, t, lost_track);
    if (fraction != 1.0) {  // the motion since the previous poll, partly or not registered
      lost_x_ += (ideal_x - last_ideal_x_) * (1.0 - fraction);
      lost_y_ += (ideal_y - last_ideal_y_) * (1.0 - fraction);
    }
    last_ideal_x_ = ideal_x;
    last_ideal_y_ = ideal_y;
    stalled = stalled_.contains(faults_.stalled, t_us);
  }
  // lost_ is 0.0 without faults: the sums are those of the original model.
  const auto total_x = static_cast<std::int64_t>(std::llround(ideal_x + noise_x_ - lost_x_));
  const auto total_y = static_cast<std::int64_t>(std::llround(ideal_y + noise_y_ - lost_y_));
  if (lost_track) {  // no report, and the noise of the gap goes with the motion
    sent_x_ = total_x;
    sent_y_ = total_y;
    schedule_next();
    return false;
  }
  if (stalled) {  // no poll: the sensor holds its counts for the next one
    schedule_next();
    return false;
  }
  const std::int64_t dx = total_x - sent_x_, dy = total_y - sent_y_;
  sent_x_ = total_x;
  sent_y_ = total_y;
  schedule_next();

  if (dx == 0 && dy == 0) return false;  // a mouse that did not move sends nothing
  if (dropout_probability_ > 0.0 && uniform_(dropout_rng_) < dropout_probability_)
    return false;  // the report is lost, and its counts with it
  out.t_us = t_us;
  out.device = index_;
  out.kind = FrameKind::motion;
  out.dx = static_cast<std::int32_t>(dx);
  out.dy = static_cast<std::int32_t>(dy);
  return true;
}

}  // namespace odomice::sim
