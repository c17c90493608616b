#include "acquisition_worker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "odomice/paced_reader.hpp"

namespace odomice::ui {

std::atomic<int> AcquisitionWorker::alive_{0};

namespace {

using Clock = std::chrono::steady_clock;

// Stream time read per unpaced round: small enough that stop/pause/seek
// answer within a few milliseconds even at 16× or flat out.
constexpr std::int64_t kUnpacedChunkUs = 50'000;
// Wall time between paced rounds: well below a 30 Hz repaint.
constexpr std::chrono::milliseconds kPacedSleep{4};

TrackerOptions for_source(const EstimatorOptions& estimator, const OpenedSource& opened) {
  TrackerOptions options;
  options.estimator = estimator;
  options.live = opened.real_time;
  options.delivery_latency_us = opened.source->delivery_latency_us();
  return options;
}

}  // namespace

AcquisitionWorker::AcquisitionWorker(OpenedSource opened, EstimatorOptions estimator,
                                     AcquisitionOptions options)
    : device_to_mouse_(opened.device_to_mouse),
      tracker_(opened.mice, opened.device_to_mouse, for_source(estimator, opened)),
      mouse_count_(opened.mice.size()),
      real_time_(opened.real_time),
      buffer_(opened.mice.size()),
      fast_forward_until_us_(options.fast_forward_until_s < 0
                                 ? -1
                                 : std::int64_t(std::llround(options.fast_forward_until_s * 1e6))),
      live_counters_(std::move(opened.live_counters)),
      paused_(options.start_paused),
      speed_(options.speed) {
  source_ = std::move(opened.source);
  devices_ = source_->devices();
  tracker_.add_sink(*this);
}

void AcquisitionWorker::on_step(const Step& step) {
  batch_->append(step);
  ++emitted_;
}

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
  reanchor_ = true;
  control_cv_.notify_all();
}

void AcquisitionWorker::set_paused(bool paused) {
  paused_ = paused;
  reanchor_ = true;
  control_cv_.notify_all();
}

void AcquisitionWorker::reset_pose() { reset_pose_ = true; }

bool AcquisitionWorker::seek(double t_s) {
  if (real_time_) return false;
  if (log_.full()) return false;  // (read by the owner's thread: a stale false only re-opens)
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

bool AcquisitionWorker::wait_for(std::chrono::milliseconds ms) {
  std::unique_lock lock(control_mutex_);
  control_cv_.wait_for(lock, ms, [this] { return stop_.load() || seek_request_us_.load() != kNoSeek; });
  return !stop_;
}

void AcquisitionWorker::process(const Frame* frames, std::size_t n, StepBatch& local,
                                Tracker::WallClock::time_point read_at) {
  if (n == 0) return;
  if (reset_pose_.exchange(false)) {
    tracker_.reset_pose();
    local.reset_at = long(local.steps.size());
    ++resets_;
    // Checkpoints from here on were taken before a seek back, by a run that
    // never got this reset: restoring one later would drop it from the
    // estimator while the history keeps its reset-relative poses (a jump).
    const auto stale = std::lower_bound(checkpoints_.begin(), checkpoints_.end(), frames[0].t_us,
                                        [](const Checkpoint& c, std::int64_t t) { return c.done_us < t; });
    checkpoints_.erase(stale, checkpoints_.end());
    checkpoint_count_ = checkpoints_.size();
  }
  {
    std::lock_guard lock(recorder_mutex_);
    if (recorder_) {
      for (std::size_t i = 0; i < n; ++i) {
        if (auto st = recorder_->write(frames[i]); !st) {
          local.errors.push_back("recording stopped: " + st.error().message);
          (void)recorder_->close();
          recorder_.reset();
          break;
        }
      }
      if (recorder_) (void)recorder_->flush();
    }
  }
  batch_ = &local;
  tracker_.push(std::span<const Frame>(frames, n), read_at);
  if (first_us_ < 0) first_us_ = frames[0].t_us;
  for (std::size_t i = 0; i < n; ++i) {
    const Frame& f = frames[i];
    const int mouse = f.device < device_to_mouse_.size() ? device_to_mouse_[f.device] : -1;
    if (mouse >= 0 && std::size_t(mouse) < mouse_count_ && f.kind == FrameKind::motion) {
      ++local.frames[std::size_t(mouse)];
      local.abs_counts[std::size_t(mouse)] += std::abs(double(f.dx)) + std::abs(double(f.dy));
    }
  }
  local.frames_total += n;
  local.stream_us = frames[n - 1].t_us;
  local.first_us = first_us_;
}

void AcquisitionWorker::publish(StepBatch& local) {
  if (local.steps.empty() && local.frames_total == 0 && !local.finished && local.errors.empty() &&
      local.truncate_to < 0)
    return;
  if (live_counters_) local.live = live_counters_();
  buffer_.produce([&local](StepBatch& pending) { pending.merge(local); });
  local.reset(mouse_count_);
  local.first_step = emitted_;
}

void AcquisitionWorker::run() {
  if (real_time_)
    run_real_time();
  else
    run_paced();
}

void AcquisitionWorker::run_paced() {
  PacedReader reader(*source_);
  StepBatch local(mouse_count_);
  std::vector<Frame> frames;
  std::int64_t anchor_stream_us = 0;  // stream time at anchor_wall
  Clock::time_point anchor_wall;
  std::int64_t done_us = -1;          // everything at or before this was read
  std::size_t log_pos = 0;            // next frame from the log; log_.size(): from the source
  bool ended = false;                 // finish() done and published
  const std::int64_t checkpoint_us = std::int64_t(kCheckpointS * 1e6);

  auto fail = [&](const Error& e) {
    local.errors.push_back(e.message);
    publish(local);
  };
  auto next_time = [&]() -> Result<std::optional<std::int64_t>> {
    if (log_pos < log_.size()) return std::optional<std::int64_t>(log_.at(log_pos).t_us);
    return reader.peek_time_us();
  };
  // Frames with t <= until_us: first those already in the log, then new ones
  // from the source, which the log keeps.
  auto read_until = [&](std::int64_t until_us) -> Status {
    for (; log_pos < log_.size(); ++log_pos) {
      const Frame f = log_.at(log_pos);
      if (f.t_us > until_us) return {};
      frames.push_back(f);
    }
    const std::size_t from = frames.size();
    if (auto st = reader.read_until(until_us, frames); !st) return st;
    for (std::size_t i = from; i < frames.size(); ++i) log_.append(frames[i]);
    log_pos = log_.size();
    return {};
  };
  auto at_end = [&] { return log_pos >= log_.size() && reader.at_end(); };
  auto take_checkpoint = [&] {
    if (log_.full()) return;
    if (!checkpoints_.empty() && done_us < checkpoints_.back().done_us + checkpoint_us) return;
    checkpoints_.push_back({done_us, log_pos, emitted_, resets_, first_us_, tracker_.checkpoint()});
    checkpoint_count_ = checkpoints_.size();
  };
  auto seek_back = [&](std::int64_t target_us) {
    // The newest checkpoint at or before the target (the first is at the start).
    auto it = std::upper_bound(checkpoints_.begin(), checkpoints_.end(), target_us,
                               [](std::int64_t t, const Checkpoint& c) { return t < c.done_us; });
    if (it != checkpoints_.begin()) --it;
    const Checkpoint& cp = *it;
    tracker_.restore(cp.tracker);
    log_pos = cp.log_pos;
    done_us = cp.done_us;
    emitted_ = cp.steps;
    resets_ = cp.resets;
    first_us_ = cp.first_us;
    // Later checkpoints stay valid (same frames, same estimator) unless a
    // pose reset happened after this one: the re-run will not repeat it.
    auto stale = std::find_if(it, checkpoints_.end(), [&](const Checkpoint& c) { return c.resets != cp.resets; });
    checkpoints_.erase(stale, checkpoints_.end());
    checkpoint_count_ = checkpoints_.size();
    local.reset(mouse_count_);
    local.first_step = emitted_;
    local.truncate_to = long(emitted_);
    local.truncate_resets = resets_;
    local.stream_us = done_us;
    local.first_us = first_us_;
    ended = false;
  };

  while (!stop_) {
    if (const std::int64_t target = seek_request_us_.exchange(kNoSeek); target != kNoSeek) {
      if (done_us >= 0 && target < done_us) seek_back(target);
      fast_forward_until_us_ = target;
      reanchor_ = true;
    }
    if (ended) {  // wait at the end for a seek back (or stop)
      if (!wait_for(std::chrono::milliseconds(50))) break;
      continue;
    }
    auto next = next_time();
    if (!next) return fail(next.error());
    if (done_us < 0) {
      done_us = next->value_or(0) - 1;
      take_checkpoint();  // the start: a seek back before the first 10 s restores it
    }
    // A seek fast-forwards even while paused, so the paused view shows the target.
    if (paused_ && !(fast_forward_until_us_ >= 0 && done_us < fast_forward_until_us_)) {
      if (!wait_for(std::chrono::milliseconds(50))) break;
      continue;
    }

    const double speed = speed_;
    std::int64_t until_us;
    const bool fast_forward = fast_forward_until_us_ >= 0 && done_us < fast_forward_until_us_;
    if (fast_forward || speed <= 0) {
      // Skip idle gaps at once, then read a bounded chunk of stream time.
      const std::int64_t from = std::max(done_us, next->value_or(done_us));
      until_us = from + kUnpacedChunkUs;
      if (fast_forward) until_us = std::min(until_us, fast_forward_until_us_);
      reanchor_ = true;
    } else {
      const auto now = Clock::now();
      if (reanchor_.exchange(false)) {
        anchor_wall = now;
        anchor_stream_us = done_us;
        // A fresh start (nothing read yet) begins at the first frame, not at 0.
      }
      const double wall_us = std::chrono::duration<double, std::micro>(now - anchor_wall).count();
      until_us = anchor_stream_us + std::int64_t(wall_us * speed);
    }
    frames.clear();
    if (auto st = read_until(until_us); !st) return fail(st.error());
    if (until_us > done_us) done_us = until_us;
    process(frames.data(), frames.size(), local, Tracker::WallClock::now());
    take_checkpoint();
    if (at_end()) {
      batch_ = &local;
      tracker_.finish();
      local.finished = true;
      publish(local);
      ended = true;
      continue;
    }
    publish(local);
    if (!fast_forward && speed > 0 && !wait_for(kPacedSleep)) break;
  }
}

void AcquisitionWorker::run_real_time() {
  StepBatch local(mouse_count_);
  std::vector<Frame> frames(4096);
  while (!stop_) {
    auto n = source_->read(frames);
    if (!n) {
      local.errors.push_back(n.error().message);
      publish(local);
      return;
    }
    // One wall-clock read per read(): its frames were all read at that moment.
    process(frames.data(), *n, local, Tracker::WallClock::now());
    batch_ = &local;
    if (*n == 0 && source_->at_end()) {
      tracker_.finish();
      local.finished = true;
      publish(local);
      return;
    }
    // Still mice: the clock goes on, so do the steps (the live idle rule).
    tracker_.advance_idle();
    publish(local);
  }
}

}  // namespace odomice::ui
