// SPDX-License-Identifier: MIT
// Odometer: the worker thread around a TrackingRun of the Odometer's
// Tracker, publishing each step (odometer.hpp). The factories are in open_odometer.cpp.
#include "odometer_impl.hpp"

#include <algorithm>

#include "odomice/speed_limit.hpp"
#include "odomice/tracking_run.hpp"

namespace odomice {
namespace {

TrackerOptions tracker_options(const OdometerOptions& options, const Source& source, bool live) {
  TrackerOptions o;
  o.estimator = options.estimator;
  o.live = live;
  o.delivery_latency_us = source.delivery_latency_us();
  return o;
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
      tracker(calibration.mice, device_to_mouse, tracker_options(options, *source, live)) {
  current.mice.resize(calibration.mice.size());
  for (std::size_t i = 0; i < current.mice.size(); ++i)
    current.mice[i].max_speed_mps = speed_limit_mps(calibration.mice[i], options.estimator);
  latest = current;
  tracker.add_sink(*this);
}

void Odometer::Impl::on_frame(const Frame& f) {
  if (f.kind != FrameKind::motion || f.device >= device_to_mouse.size()) return;
  const int mouse = device_to_mouse[f.device];
  if (mouse >= 0) ++current.mice[std::size_t(mouse)].frames;
}

void Odometer::Impl::on_step(const Step& step) {
  current.t_s = step.t_s;
  current.pose = step.pose;
  current.twist = step.twist;
  current.step_s = step.duration_s;
  current.fitted_mice = step.fitted_mice;
  current.coasted = step.coasted;
  current.corrected = step.corrected;
  current.corrections += step.corrected ? 1 : 0;
  ++current.steps;
  for (std::size_t i = 0; i < current.mice.size(); ++i) {
    MouseStatus& m = current.mice[i];
    m.health = i < step.health.size() ? step.health[i] : MouseHealth::ok;
    m.reason = explain(m.health);
    m.residual_m = i < step.residual_m.size() ? step.residual_m[i] : 0.0;
    m.outlier = i < step.outlier.size() && step.outlier[i] != 0;
    m.sensor_speed_mps = i < step.sensor_speed_mps.size() ? step.sensor_speed_mps[i] : 0.0;
  }
  {
    std::lock_guard lock(latest_mutex);
    latest = current;  // same sizes every time: no allocation
  }
  if (on_update) on_update(current);
}

void Odometer::Impl::run() {
  TrackingRunOptions run_options;
  run_options.speed = options.real_time ? 1.0 : 0.0;  // live ignores it
  run_options.tracker_mutex = &engine_mutex;          // reset_pose() from other threads
  TrackingRun tracking(*source, tracker, run_options);
  // A stopped run does not flush its last steps (odometer.hpp: stop()).
  Status st = tracking.run([this](std::chrono::microseconds wait) {
    std::unique_lock lock(control_mutex);
    control_cv.wait_for(lock, wait, [this] { return stop_requested; });
    return !stop_requested;
  });
  finish(std::move(st));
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
    impl_->tracker.reset_pose(pose);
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
