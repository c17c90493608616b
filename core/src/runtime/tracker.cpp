// SPDX-License-Identifier: MIT
// Tracker: the one place that owns an Estimator and feeds it (tracker.hpp).
#include "odomice/tracker.hpp"

#include <algorithm>

namespace odomice {
namespace {

EstimatorOptions for_stream(EstimatorOptions options, bool live) {
  // Live mice are read in rounds: a frame may come after a later one of
  // another mouse (live_source.hpp); the estimator waits that long for it.
  if (live) options.reorder_window_s = std::max(options.reorder_window_s, kLiveReorderWindowS);
  return options;
}

}  // namespace

Tracker::Tracker(std::vector<MouseModel> mice, std::vector<int> device_to_mouse, TrackerOptions options)
    : device_to_mouse_(std::move(device_to_mouse)),
      options_(options),
      estimator_(std::move(mice), device_to_mouse_, for_stream(options.estimator, options.live)),
      clock_(std::max(kLiveIdleMarginUs, options.delivery_latency_us)) {
  bind_callback();
}

void Tracker::bind_callback() {
  on_step_ = [this](const Step& step) { deliver(step); };
}

Result<Tracker> Tracker::create(const Calibration& calibration, const std::vector<DeviceInfo>& devices,
                                TrackerOptions options) {
  auto map = match_devices(calibration, devices);
  if (!map) return std::move(map).error();
  return Tracker(calibration.mice, std::move(*map), options);
}

Tracker::Tracker(Tracker&& other) noexcept
    : device_to_mouse_(std::move(other.device_to_mouse_)),
      options_(other.options_),
      estimator_(std::move(other.estimator_)),
      sinks_(std::move(other.sinks_)),
      provisional_sinks_(std::move(other.provisional_sinks_)),
      clock_(other.clock_),
      counts_(other.counts_) {
  bind_callback();
}

Tracker& Tracker::operator=(Tracker&& other) noexcept {
  device_to_mouse_ = std::move(other.device_to_mouse_);
  options_ = other.options_;
  estimator_ = std::move(other.estimator_);
  sinks_ = std::move(other.sinks_);
  provisional_sinks_ = std::move(other.provisional_sinks_);
  clock_ = other.clock_;
  counts_ = other.counts_;
  bind_callback();
  return *this;
}
Tracker::~Tracker() = default;

void Tracker::add_sink(StepSink& sink) {
  if (std::find(sinks_.begin(), sinks_.end(), &sink) != sinks_.end()) return;
  sinks_.push_back(&sink);
  if (sink.wants_provisional()) provisional_sinks_.push_back(&sink);
}

void Tracker::remove_sink(StepSink& sink) {
  std::erase(sinks_, &sink);
  std::erase(provisional_sinks_, &sink);
}

void Tracker::deliver(const Step& step) {
  ++counts_.steps;
  for (StepSink* s : sinks_) s->on_step(step);
}

void Tracker::push(std::span<const Frame> frames, WallClock::time_point read_at) {
  if (counts_.finished) return;
  for (const Frame& f : frames) {
    for (StepSink* s : sinks_) s->on_frame(f);
    ++counts_.frames;
    if (counts_.first_frame_us < 0) counts_.first_frame_us = f.t_us;
    counts_.last_frame_us = std::max(counts_.last_frame_us, f.t_us);
    // A device a live source appended after the mapping was made: no mouse.
    if (f.device >= device_to_mouse_.size()) continue;
    if (options_.live && f.kind == FrameKind::motion) clock_.saw(f.t_us, read_at);
    estimator_.push(f, on_step_);
  }
  if (!frames.empty() && !provisional_sinks_.empty()) {
    const TimedPose now = estimator_.provisional_pose();
    for (StepSink* s : provisional_sinks_) s->on_provisional(now);
  }
}

std::optional<std::int64_t> Tracker::idle_now_us(WallClock::time_point now) const {
  if (!options_.live || !clock_.known()) return std::nullopt;
  return clock_.now_us(now);
}

void Tracker::advance_idle(WallClock::time_point now) {
  if (counts_.finished) return;
  const auto now_us = idle_now_us(now);
  if (!now_us) return;
  estimator_.advance(*now_us, on_step_);
  for (StepSink* s : sinks_) s->on_advance(*now_us);
}

void Tracker::finish() {
  if (counts_.finished) return;
  estimator_.finish(on_step_);
  counts_.finished = true;
  for (StepSink* s : sinks_) s->on_finish();
}

bool Tracker::finished() const noexcept { return counts_.finished; }

void Tracker::reset_pose(const Pose2& pose) {
  estimator_.reset_pose(pose);
  ++counts_.resets;
}

Pose2 Tracker::pose() const noexcept { return estimator_.pose(); }
TimedPose Tracker::provisional_pose() const noexcept { return estimator_.provisional_pose(); }
std::uint64_t Tracker::steps() const noexcept { return counts_.steps; }
std::uint64_t Tracker::frames() const noexcept { return counts_.frames; }
std::uint64_t Tracker::resets() const noexcept { return counts_.resets; }
std::int64_t Tracker::first_frame_us() const noexcept { return counts_.first_frame_us; }
std::int64_t Tracker::last_frame_us() const noexcept { return counts_.last_frame_us; }
const std::vector<MouseModel>& Tracker::mice() const noexcept { return estimator_.mice(); }
const std::vector<int>& Tracker::device_to_mouse() const noexcept { return device_to_mouse_; }
const TrackerOptions& Tracker::options() const noexcept { return options_; }
const EstimatorOptions& Tracker::estimator_options() const noexcept { return estimator_.options(); }

Tracker::Checkpoint Tracker::checkpoint() const { return Checkpoint(estimator_, counts_); }

void Tracker::restore(const Checkpoint& c) {
  estimator_ = c.estimator_;
  counts_ = c.counts_;
}

}  // namespace odomice
