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
      clock_(other.clock_),
      steps_(other.steps_), frames_(other.frames_), resets_(other.resets_),
      first_frame_us_(other.first_frame_us_), last_frame_us_(other.last_frame_us_),
      finished_(other.finished_) {
  bind_callback();
}

Tracker& Tracker::operator=(Tracker&& other) noexcept {
  device_to_mouse_ = std::move(other.device_to_mouse_);
  options_ = other.options_;
  estimator_ = std::move(other.estimator_);
  sinks_ = std::move(other.sinks_);
  clock_ = other.clock_;
  steps_ = other.steps_;
  frames_ = other.frames_;
  resets_ = other.resets_;
  first_frame_us_ = other.first_frame_us_;
  last_frame_us_ = other.last_frame_us_;
  finished_ = other.finished_;
  bind_callback();
  return *this;
}
Tracker::~Tracker() = default;

void Tracker::add_sink(StepSink& sink) {
  if (std::find(sinks_.begin(), sinks_.end(), &sink) == sinks_.end()) sinks_.push_back(&sink);
}

void Tracker::remove_sink(StepSink& sink) { std::erase(sinks_, &sink); }

void Tracker::deliver(const Step& step) {
  ++steps_;
  for (StepSink* s : sinks_) s->on_step(step);
}

void Tracker::push(std::span<const Frame> frames, WallClock::time_point read_at) {
  if (finished_) return;
  for (const Frame& f : frames) {
    for (StepSink* s : sinks_) s->on_frame(f);
    ++frames_;
    if (first_frame_us_ < 0) first_frame_us_ = f.t_us;
    last_frame_us_ = std::max(last_frame_us_, f.t_us);
    // A device a live source appended after the mapping was made: no mouse.
    if (f.device >= device_to_mouse_.size()) continue;
    if (options_.live && f.kind == FrameKind::motion) clock_.saw(f.t_us, read_at);
    estimator_.push(f, on_step_);
  }
}

std::optional<std::int64_t> Tracker::idle_now_us(WallClock::time_point now) const {
  if (!options_.live || !clock_.known()) return std::nullopt;
  return clock_.now_us(now);
}

void Tracker::advance_idle(WallClock::time_point now) {
  if (finished_) return;
  const auto now_us = idle_now_us(now);
  if (!now_us) return;
  estimator_.advance(*now_us, on_step_);
  for (StepSink* s : sinks_) s->on_advance(*now_us);
}

void Tracker::finish() {
  if (finished_) return;
  estimator_.finish(on_step_);
  finished_ = true;
  for (StepSink* s : sinks_) s->on_finish();
}

bool Tracker::finished() const noexcept { return finished_; }

void Tracker::reset_pose(const Pose2& pose) {
  estimator_.reset_pose(pose);
  ++resets_;
}

Pose2 Tracker::pose() const noexcept { return estimator_.pose(); }
TimedPose Tracker::provisional_pose() const noexcept { return estimator_.provisional_pose(); }
std::uint64_t Tracker::steps() const noexcept { return steps_; }
std::uint64_t Tracker::frames() const noexcept { return frames_; }
std::uint64_t Tracker::resets() const noexcept { return resets_; }
std::int64_t Tracker::first_frame_us() const noexcept { return first_frame_us_; }
std::int64_t Tracker::last_frame_us() const noexcept { return last_frame_us_; }
const std::vector<MouseModel>& Tracker::mice() const noexcept { return estimator_.mice(); }
const std::vector<int>& Tracker::device_to_mouse() const noexcept { return device_to_mouse_; }
const TrackerOptions& Tracker::options() const noexcept { return options_; }
const EstimatorOptions& Tracker::estimator_options() const noexcept { return estimator_.options(); }

Tracker::Checkpoint Tracker::checkpoint() const {
  Checkpoint c(estimator_);
  c.steps_ = steps_;
  c.frames_ = frames_;
  c.resets_ = resets_;
  c.first_frame_us_ = first_frame_us_;
  c.last_frame_us_ = last_frame_us_;
  c.finished_ = finished_;
  return c;
}

void Tracker::restore(const Checkpoint& c) {
  estimator_ = c.estimator_;
  steps_ = c.steps_;
  frames_ = c.frames_;
  resets_ = c.resets_;
  first_frame_us_ = c.first_frame_us_;
  last_frame_us_ = c.last_frame_us_;
  finished_ = c.finished_;
}

}  // namespace odomice
