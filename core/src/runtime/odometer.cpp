// Odometer: the worker thread that reads a Source into an Estimator and
// publishes each step (odometer.hpp). The factories are in open_odometer.cpp.
#include "odometer_impl.hpp"

#include <algorithm>

#include "odomice/paced_reader.hpp"
#include "odomice/stream_clock.hpp"

namespace odomice {
namespace {

using Clock = StreamClock::WallClock;

// A paced replay sleeps until its next frame is due, but never longer than
// this, so stop() and a late wall clock are answered quickly.
constexpr std::chrono::microseconds kMaxPacedSleep{20'000};
constexpr std::size_t kReadFrames = 4096;

EstimatorOptions estimator_options(EstimatorOptions options, bool live) {
  // Live mice are read in rounds: a frame may come after a later one of
  // another mouse (live_source.hpp); the estimator waits that long for it.
  if (live) options.reorder_window_s = std::max(options.reorder_window_s, kLiveReorderWindowS);
  return options;
}

}  // namespace

Odometer::Impl::Impl(Calibration cal, std::unique_ptr<Source> src, std::vector<int> map,
                     OdometerOptions opts, bool live_clock)
    : calibration(std::move(cal)),
      source(std::move(src)),
      device_to_mouse(std::move(map)),
      options(std::move(opts)),
      live(live_clock),
      device_list(source->devices()),
      source_description(source->description()),
      estimator(calibration.mice, device_to_mouse, estimator_options(options.estimator, live)) {
  current.mice.resize(calibration.mice.size());
  latest = current;
  step_callback = [this](const Step& step) { on_step(step); };
}

void Odometer::Impl::push(const Frame* frames, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const Frame& f = frames[i];
    if (f.device >= device_to_mouse.size()) continue;  // a device the source appended later
    const int mouse = device_to_mouse[f.device];
    if (mouse >= 0 && f.kind == FrameKind::motion) ++current.mice[std::size_t(mouse)].frames;
    estimator.push(f, step_callback);
  }
}

void Odometer::Impl::on_step(const Step& step) {
  current.t_s = step.t_s;
  current.pose = step.pose;
  current.twist = step.twist;
  current.step_s = step.duration_s;
  current.fitted_mice = step.fitted_mice;
  ++current.steps;
  for (std::size_t i = 0; i < current.mice.size(); ++i) {
    MouseStatus& m = current.mice[i];
    m.health = i < step.health.size() ? step.health[i] : MouseHealth::ok;
    m.residual_m = i < step.residual_m.size() ? step.residual_m[i] : 0.0;
    m.outlier = i < step.outlier.size() && step.outlier[i] != 0;
  }
  {
    std::lock_guard lock(latest_mutex);
    latest = current;  // same sizes every time: no allocation
  }
  if (on_update) on_update(current);
}

bool Odometer::Impl::sleep_for(std::chrono::microseconds duration) {
  std::unique_lock lock(control_mutex);
  control_cv.wait_for(lock, duration, [this] { return stop_requested; });
  return !stop_requested;
}

void Odometer::Impl::run() {
  if (live) {
    run_live();
  } else if (options.real_time) {
    run_paced();
  } else {
    run_flat_out();
  }
}

void Odometer::Impl::run_live() {
  std::vector<Frame> frames(kReadFrames);
  bool any_frame = false;
  while (sleep_for(std::chrono::microseconds(0))) {
    auto n = source->read(frames);
    if (!n) return finish(std::move(n).error());
    std::lock_guard lock(engine_mutex);
    if (*n > 0) {
      push(frames.data(), *n);
      any_frame = true;
    } else if (source->at_end()) {
      estimator.finish(step_callback);
      return finish({});
    } else if (any_frame) {
      // Still mice send nothing, but the clock goes on: close the due steps
      // (they show zero motion), so the pose's time keeps up.
      estimator.advance(monotonic_now_us(), step_callback);
    }
  }
  finish({});
}

void Odometer::Impl::run_paced() {
  PacedReader reader(*source);
  std::vector<Frame> frames;
  std::int64_t stream0_us = 0;
  Clock::time_point wall0;
  bool anchored = false;
  while (sleep_for(std::chrono::microseconds(0))) {
    auto next = reader.peek_time_us();
    if (!next) return finish(std::move(next).error());
    if (!next->has_value()) {
      std::lock_guard lock(engine_mutex);
      estimator.finish(step_callback);
      return finish({});
    }
    if (!anchored) {  // the replay starts at the first frame, now
      stream0_us = **next;
      wall0 = Clock::now();
      anchored = true;
    }
    const std::int64_t now_us =
        stream0_us + std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - wall0).count();
    if (**next > now_us) {
      sleep_for(std::min(std::chrono::microseconds(**next - now_us), kMaxPacedSleep));
      continue;
    }
    frames.clear();
    if (Status st = reader.read_until(now_us, frames); !st) return finish(std::move(st));
    std::lock_guard lock(engine_mutex);
    push(frames.data(), frames.size());
  }
  finish({});
}

void Odometer::Impl::run_flat_out() {
  std::vector<Frame> frames(kReadFrames);
  while (sleep_for(std::chrono::microseconds(0))) {
    auto n = source->read(frames);
    if (!n) return finish(std::move(n).error());
    std::lock_guard lock(engine_mutex);
    if (*n == 0) {
      estimator.finish(step_callback);
      return finish({});
    }
    push(frames.data(), *n);
  }
  finish({});
}

void Odometer::Impl::finish(Status status) {
  {
    std::lock_guard lock(status_mutex);
    end_status = std::move(status);
  }
  is_running = false;
}

// --- Odometer -----------------------------------------------------------------

Odometer::Odometer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Odometer::~Odometer() {
  stop();
  (void)wait();
}

Status Odometer::start(UpdateCallback on_update) {
  std::lock_guard lock(impl_->control_mutex);
  if (impl_->started) return Error{Errc::invalid_argument, "odometer: start() called twice"};
  impl_->started = true;
  impl_->on_update = std::move(on_update);
  impl_->is_running = true;
  Impl* impl = impl_.get();
  impl_->worker = std::thread([impl] {
    impl->worker_id = std::this_thread::get_id();
    impl->run();
  });
  return {};
}

void Odometer::stop() {
  {
    std::lock_guard lock(impl_->control_mutex);
    impl_->stop_requested = true;
  }
  impl_->control_cv.notify_all();
}

Status Odometer::wait() {
  if (std::this_thread::get_id() == impl_->worker_id.load())
    return Error{Errc::invalid_argument, "odometer: wait() called from its own callback"};
  {
    std::lock_guard lock(impl_->control_mutex);
    if (!impl_->started) return {};
  }
  {
    std::lock_guard lock(impl_->join_mutex);  // two threads waiting: one joins
    if (impl_->worker.joinable()) impl_->worker.join();
  }
  return status();
}

bool Odometer::running() const { return impl_->is_running; }

Status Odometer::status() const {
  std::lock_guard lock(impl_->status_mutex);
  return impl_->end_status;
}

OdometryUpdate Odometer::latest() const {
  std::lock_guard lock(impl_->latest_mutex);
  return impl_->latest;
}

void Odometer::latest(OdometryUpdate& out) const {
  std::lock_guard lock(impl_->latest_mutex);
  out = impl_->latest;
}

void Odometer::reset_pose(const Pose2& pose) {
  auto apply = [&] {
    impl_->estimator.reset_pose(pose);
    impl_->current.pose = pose;
    ++impl_->current.resets;
    std::lock_guard lock(impl_->latest_mutex);
    impl_->latest.pose = pose;
    impl_->latest.resets = impl_->current.resets;
  };
  if (std::this_thread::get_id() == impl_->worker_id.load()) {
    apply();  // from the callback: the worker already holds the engine
  } else {
    std::lock_guard lock(impl_->engine_mutex);
    apply();
  }
}

std::string Odometer::description() const { return impl_->source_description; }
std::vector<DeviceInfo> Odometer::devices() const { return impl_->device_list; }
const Calibration& Odometer::calibration() const { return impl_->calibration; }

}  // namespace odomice
