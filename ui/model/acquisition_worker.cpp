// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/acquisition_worker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace odomice::ui {

std::atomic<int> AcquisitionWorker::alive_{0};

namespace {

// Wall time between paced rounds at most: well below a 30 Hz repaint.
constexpr std::chrono::microseconds kPacedSleep{4000};
// At the end of a replay, or paused: how often to look for a seek or a stop.
constexpr std::chrono::milliseconds kIdleWait{50};

TrackerOptions for_source(const EstimatorOptions& estimator, const OpenedSource& opened) {
  TrackerOptions options;
  options.estimator = estimator;
  options.live = opened.real_time;
  options.delivery_latency_us = opened.source->delivery_latency_us();
  return options;
}

TrackingRunOptions run_options(const AcquisitionOptions& options) {
  TrackingRunOptions o;
  o.speed = options.speed;
  o.paused = options.start_paused;
  o.seekable = true;  // ignored for live sources
  o.checkpoint_every_s = AcquisitionWorker::kCheckpointS;
  o.fast_forward_until_us =
      options.fast_forward_until_s < 0 ? -1 : std::int64_t(std::llround(options.fast_forward_until_s * 1e6));
  return o;
}

}  // namespace

AcquisitionWorker::AcquisitionWorker(OpenedSource opened, EstimatorOptions estimator,
                                     AcquisitionOptions options)
    : device_to_mouse_(opened.device_to_mouse),
      tracker_(opened.mice, opened.device_to_mouse, for_source(estimator, opened)),
      mouse_count_(opened.mice.size()),
      real_time_(opened.real_time),
      buffer_(opened.mice.size()),
      live_counters_(std::move(opened.live_counters)),
      paused_(options.start_paused),
      speed_(options.speed) {
  source_ = std::move(opened.source);
  devices_ = source_->devices();
  tracker_.add_sink(*this);
  TrackingRunOptions o = run_options(options);
  // on_frame() records while the run pushes: the recorder's lock is held
  // around the Tracker calls only, never around a live read() that waits
  // for the mice (the GUI thread asks recording() meanwhile).
  o.tracker_mutex = &recorder_mutex_;
  run_ = std::make_unique<TrackingRun>(*source_, tracker_, o);
}

void AcquisitionWorker::on_frame(const Frame& f) {
  if (recorder_) {  // recorder_mutex_ is held by the run around this push
    if (auto st = recorder_->write(f); !st) {
      batch_->errors.push_back("recording stopped: " + st.error().message);
      (void)recorder_->close();
      recorder_.reset();
    }
  }
  const int mouse = f.device < device_to_mouse_.size() ? device_to_mouse_[f.device] : -1;
  if (mouse >= 0 && std::size_t(mouse) < mouse_count_ && f.kind == FrameKind::motion) {
    ++batch_->frames[std::size_t(mouse)];
    batch_->abs_counts[std::size_t(mouse)] += std::abs(double(f.dx)) + std::abs(double(f.dy));
  }
  ++batch_->frames_total;
  batch_->stream_us = f.t_us;
}

void AcquisitionWorker::on_step(const Step& step) { batch_->append(step); }

AcquisitionWorker::~AcquisitionWorker() {
  stop();
  (void)stop_recording();
}

void AcquisitionWorker::start() {
  if (thread_.joinable()) return;
  stop_ = false;
  ++alive_;
  thread_ = std::thread([this] {
    run();
    --alive_;
  });
}

void AcquisitionWorker::stop() {
  {
    std::lock_guard lock(control_mutex_);
    stop_ = true;
  }
  control_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void AcquisitionWorker::set_speed(double speed) {
  speed_ = speed;
  control_changed_ = true;
  control_cv_.notify_all();
}

void AcquisitionWorker::set_paused(bool paused) {
  paused_ = paused;
  control_changed_ = true;
  control_cv_.notify_all();
}

void AcquisitionWorker::reset_pose() { reset_pose_ = true; }

bool AcquisitionWorker::seek(double t_s) {
  if (real_time_) return false;
  if (log_full_) return false;  // (set by the acquisition thread: a stale false only re-opens)
  seek_request_us_ = std::int64_t(std::llround(std::max(t_s, 0.0) * 1e6));
  control_cv_.notify_all();
  return true;
}

Status AcquisitionWorker::start_recording(const std::string& path) {
  auto writer = RecordingWriter::create(path, devices_);
  if (!writer) return std::move(writer).error();
  std::lock_guard lock(recorder_mutex_);
  if (recorder_) (void)recorder_->close();
  recorder_ = std::move(*writer);
  return {};
}

Status AcquisitionWorker::stop_recording() {
  std::unique_ptr<RecordingWriter> writer;
  {
    std::lock_guard lock(recorder_mutex_);
    writer = std::move(recorder_);
  }
  if (!writer) return {};
  return writer->close();
}

bool AcquisitionWorker::recording() const {
  std::lock_guard lock(recorder_mutex_);
  return recorder_ != nullptr;
}

bool AcquisitionWorker::wait_for(std::chrono::microseconds wait) {
  std::unique_lock lock(control_mutex_);
  control_cv_.wait_for(lock, wait, [this] {
    return stop_.load() || seek_request_us_.load() != kNoSeek || control_changed_.load();
  });
  return !stop_;
}

void AcquisitionWorker::round(StepBatch& local) {
  batch_ = &local;
  if (reset_pose_.exchange(false)) {
    run_->reset_pose();
    local.reset_at = long(local.steps.size());
  }
  if (control_changed_.exchange(false)) {
    run_->set_speed(speed_);
    run_->set_paused(paused_);
  }
  const Result<TrackingRun::Round> r = run_->round();  // records through on_frame()
  {
    std::lock_guard lock(recorder_mutex_);
    if (recorder_ && r && r->frames > 0) (void)recorder_->flush();
  }
  if (!r) {
    local.errors.push_back(r.error().message);
    publish(local);
    failed_ = true;
    return;
  }
  local.first_us = tracker_.first_frame_us();
  if (r->ended && !local_ended_) {
    local.finished = true;
    local_ended_ = true;
  }
  log_full_ = !run_->can_seek_back();
  checkpoint_count_ = run_->checkpoints();
  wait_ = r->wait;
  round_frames_ = r->frames;
}

void AcquisitionWorker::publish(StepBatch& local) {
  if (local.steps.empty() && local.frames_total == 0 && !local.finished && local.errors.empty() &&
      local.truncate_to < 0)
    return;
  if (live_counters_) local.live = live_counters_();
  buffer_.produce([&local](StepBatch& pending) { pending.merge(local); });
  local.reset(mouse_count_);
  local.first_step = tracker_.steps();
}

void AcquisitionWorker::run() {
  StepBatch local(mouse_count_);
  while (!stop_ && !failed_) {
    if (const std::int64_t target = seek_request_us_.exchange(kNoSeek); target != kNoSeek) {
      auto rewind = run_->seek(target);
      if (!rewind) {
        local.errors.push_back(rewind.error().message);
      } else if (*rewind) {
        // The run went back to a checkpoint: the owner keeps its history up
        // to there, the steps from the re-run follow.
        local.reset(mouse_count_);
        local.first_step = (*rewind)->steps;
        local.truncate_to = long((*rewind)->steps);
        local.truncate_resets = (*rewind)->resets;
        local.stream_us = (*rewind)->done_us;
        local.first_us = (*rewind)->first_frame_us;
        local_ended_ = false;
      }
    }
    round(local);
    if (failed_) return;
    publish(local);
    if (real_time_) {
      if (run_->ended()) return;  // a live source that ended (a robot's finished replay)
      continue;                   // read() itself waits for the mice
    }
    // Paced: until the next frame is due, at most kPacedSleep (a seek, a
    // speed change or a stop wakes it); paused or at the end: kIdleWait.
    const bool idle = run_->ended() || (round_frames_ == 0 && run_->paused());
    const auto wait = idle ? std::chrono::duration_cast<std::chrono::microseconds>(kIdleWait)
                           : std::min(wait_, kPacedSleep);
    if (wait.count() > 0 && !wait_for(wait)) break;
  }
}

}  // namespace odomice::ui
