// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/mouse_activity.hpp"

#include <algorithm>

namespace odomice::ui {

void MouseActivity::reset(std::size_t mouse_count) {
  mouse_count_ = mouse_count;
  samples_.clear();
  first_us_ = -1;
  last_report_us_.assign(mouse_count, -1);
}

void MouseActivity::add(const StepBatch& batch) {
  if (batch.stream_us < 0 || batch.frames_total == 0) return;
  if (first_us_ < 0) first_us_ = batch.first_us >= 0 ? batch.first_us : batch.stream_us;
  for (std::size_t m = 0; m < mouse_count_ && m < batch.frames.size(); ++m)
    if (batch.frames[m] > 0) last_report_us_[m] = batch.stream_us;
  samples_.push_back({batch.stream_us, batch.frames, batch.abs_counts});
  const auto keep_from = batch.stream_us - std::int64_t(kRateWindowS * 1e6);
  while (samples_.size() > 1 && samples_.front().t_us < keep_from) samples_.pop_front();
}

double MouseActivity::rate_hz(std::size_t mouse) const {
  if (samples_.size() < 2 || mouse >= mouse_count_) return 0.0;
  // Frames after the oldest sample's end, over the time they span.
  std::uint64_t frames = 0;
  for (std::size_t i = 1; i < samples_.size(); ++i) frames += samples_[i].frames[mouse];
  const double span_s = double(samples_.back().t_us - samples_.front().t_us) * 1e-6;
  return span_s > 0 ? double(frames) / span_s : 0.0;
}

double MouseActivity::silent_for_s(std::size_t mouse, std::int64_t now_us) const {
  if (mouse >= mouse_count_ || first_us_ < 0) return 0.0;
  const std::int64_t last = last_report_us_[mouse] >= 0 ? last_report_us_[mouse] : first_us_;
  return std::max<double>(0.0, double(now_us - last) * 1e-6);
}

double MouseActivity::counts_since(std::size_t mouse, std::int64_t since_us) const {
  double counts = 0;
  for (const auto& s : samples_)
    if (s.t_us >= since_us) counts += s.counts[mouse];
  return counts;
}

bool MouseActivity::moving_alone(std::size_t mouse) const {
  if (samples_.empty() || mouse >= mouse_count_ || mouse_count_ < 2) return false;
  const auto since = samples_.back().t_us - std::int64_t(kAloneWindowS * 1e6);
  const double mine = counts_since(mouse, since);
  if (mine < kAloneMinCounts) return false;
  for (std::size_t j = 0; j < mouse_count_; ++j)
    if (j != mouse && counts_since(j, since) > kAloneOthersFraction * mine) return false;
  return true;
}

}  // namespace odomice::ui
