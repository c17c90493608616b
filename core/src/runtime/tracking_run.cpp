// SPDX-License-Identifier: MIT
// TrackingRun: a Source read into a Tracker, one round at a time
// (tracking_run.hpp).
#include "odomice/tracking_run.hpp"

#include <algorithm>
#include <cmath>

namespace odomice {
namespace {

// One read() per round: large enough for a burst of 8 mice at 8 kHz between
// two rounds, small enough to stay in cache.
constexpr std::size_t kReadFrames = 4096;
// Stream time per round read as fast as possible through the PacedReader (a
// seekable run, or a paced one switched to as fast as possible, or a seek's
// fast-forward): small enough that stop, pause and seek answer within a few
// milliseconds.
constexpr std::int64_t kUnpacedChunkUs = 50'000;

}  // namespace

TrackingRun::TrackingRun(Source& source, Tracker& tracker, TrackingRunOptions options)
    : source_(source), tracker_(tracker), options_(options) {
  if (tracker_.options().live) options_.seekable = false;
  if (options_.seekable) log_ = std::make_unique<FrameLog>();
  if (!tracker_.options().live && (options_.speed > 0 || options_.seekable)) paced_.emplace(source_);
  else buffer_.resize(kReadFrames);
}

void TrackingRun::set_speed(double speed) {
  options_.speed = speed;
  anchored_ = false;  // re-anchor at the next round: the stream time reached stays
}

void TrackingRun::set_paused(bool paused) {
  options_.paused = paused;
  anchored_ = false;
}

std::unique_lock<std::mutex> TrackingRun::lock_tracker() const {
  return options_.tracker_mutex ? std::unique_lock<std::mutex>(*options_.tracker_mutex)
                                : std::unique_lock<std::mutex>();
}

void TrackingRun::push(std::span<const Frame> frames, WallClock::time_point read_at) {
  const auto lock = lock_tracker();
  tracker_.push(frames, read_at);
}

TrackingRun::Round TrackingRun::end_round(std::size_t frames) {
  const auto lock = lock_tracker();
  tracker_.finish();
  ended_ = true;
  return Round{frames, true, {}};
}

Result<TrackingRun::Round> TrackingRun::round() {
  if (ended_) return Round{0, true, options_.seekable ? kMaxPacedWait : std::chrono::microseconds{0}};
  if (tracker_.options().live) return live_round();
  // Once paced, always through the PacedReader: it may hold a frame back.
  if (paced_) return paced_round();
  if (options_.paused) return Round{0, false, kMaxPacedWait};
  if (options_.speed > 0) {
    paced_.emplace(source_);
    return paced_round();
  }
  return flat_out_round();
}

Result<TrackingRun::Round> TrackingRun::live_round() {
  auto n = source_.read(buffer_);
  if (!n) return std::move(n).error();
  // One wall-clock read per read(): its frames were all read at that moment.
  const auto read_at = WallClock::now();
  const auto lock = lock_tracker();
  tracker_.push(std::span<const Frame>(buffer_.data(), *n), read_at);
  if (*n == 0 && source_.at_end()) {
    tracker_.finish();
    ended_ = true;
    return Round{0, true, {}};
  }
  tracker_.advance_idle(WallClock::now());
  return Round{*n, false, {}};
}

Result<TrackingRun::Round> TrackingRun::flat_out_round() {
  auto n = source_.read(buffer_);
  if (!n) return std::move(n).error();
  if (*n == 0) return end_round(0);
  std::size_t take = *n;
  bool stop = false;
  if (options_.stop_after_us != std::numeric_limits<std::int64_t>::max()) {
    const auto beyond = std::find_if(buffer_.begin(), buffer_.begin() + std::ptrdiff_t(*n),
                                     [&](const Frame& f) { return f.t_us > options_.stop_after_us; });
    take = std::size_t(beyond - buffer_.begin());
    stop = take < *n;
  }
  push(std::span<const Frame>(buffer_.data(), take), WallClock::now());
  if (stop) return end_round(take);
  return Round{take, false, {}};
}

Result<std::optional<std::int64_t>> TrackingRun::next_time_us() {
  if (log_ && log_pos_ < log_->size()) return std::optional<std::int64_t>(log_->at(log_pos_).t_us);
  return paced_->peek_time_us();
}

// Into buffer_: the frames with t <= until_us, first those already in the
// log, then new ones from the source, which the log keeps.
Status TrackingRun::read_until(std::int64_t until_us) {
  buffer_.clear();
  if (log_) {
    for (; log_pos_ < log_->size(); ++log_pos_) {
      const Frame f = log_->at(log_pos_);
      if (f.t_us > until_us) return {};
      buffer_.push_back(f);
    }
  }
  const std::size_t from = buffer_.size();
  if (Status st = paced_->read_until(until_us, buffer_); !st) return st;
  if (log_) {
    for (std::size_t i = from; i < buffer_.size(); ++i) log_->append(buffer_[i]);
    log_pos_ = log_->size();
  }
  return {};
}

bool TrackingRun::at_end() { return (!log_ || log_pos_ >= log_->size()) && paced_->at_end(); }

void TrackingRun::take_checkpoint() {
  if (!log_ || log_->full()) return;
  const auto every_us = std::int64_t(options_.checkpoint_every_s * 1e6);
  if (!checkpoints_.empty() && done_us_ < checkpoints_.back().done_us + every_us) return;
  const auto lock = lock_tracker();
  checkpoints_.push_back({done_us_, log_pos_, tracker_.checkpoint()});
}

Result<TrackingRun::Round> TrackingRun::paced_round() {
  // Paused: nothing is read, unless a seek is to be shown.
  if (options_.paused && !(options_.fast_forward_until_us >= 0 &&
                           (done_us_ == kNotStarted || done_us_ < options_.fast_forward_until_us)))
    return Round{0, false, kMaxPacedWait};
  auto next = next_time_us();
  if (!next) return std::move(next).error();
  if (done_us_ == kNotStarted) {
    done_us_ = next->value_or(0) - 1;
    take_checkpoint();  // the start: a seek back before the first checkpoint period restores it
  }
  const std::int64_t ff_until = options_.fast_forward_until_us;
  const bool fast_forward = ff_until >= 0 && done_us_ < ff_until;
  if (options_.paused && !fast_forward) return Round{0, false, kMaxPacedWait};
  if (!next->has_value() || **next > options_.stop_after_us) return end_round(0);
  const std::int64_t next_us = **next;
  const auto wall_now = WallClock::now();
  std::int64_t until_us;
  double wall_us = 0.0;
  if (fast_forward || options_.speed <= 0) {
    // As fast as possible: skip an idle gap at once, then a bounded chunk of
    // stream time per round (stop, pause and seek are answered quickly).
    until_us = std::max(done_us_, next_us) + kUnpacedChunkUs;
    if (fast_forward) until_us = std::min(until_us, ff_until);
    anchored_ = false;
  } else {
    if (!anchored_) {
      // The replay (re)starts now, where it was (a fresh start: just before
      // the first frame).
      anchor_stream_us_ = done_us_;
      anchor_wall_ = wall_now;
      anchored_ = true;
    }
    wall_us = std::chrono::duration<double, std::micro>(wall_now - anchor_wall_).count();
    const std::int64_t now_us = anchor_stream_us_ + std::int64_t(wall_us * options_.speed);
    if (next_us > now_us) {
      const auto wait_us = std::int64_t(std::ceil(double(next_us - now_us) / options_.speed));
      return Round{0, false, std::min(std::chrono::microseconds(wait_us), kMaxPacedWait)};
    }
    until_us = now_us;
  }
  until_us = std::min(until_us, options_.stop_after_us);
  if (Status st = read_until(until_us); !st) return std::move(st).error();
  done_us_ = std::max(done_us_, until_us);
  if (!buffer_.empty() && anchored_) {
    // The oldest frame read is the latest against its due time.
    const double due_wall_us = double(buffer_.front().t_us - anchor_stream_us_) / options_.speed;
    max_lag_s_ = std::max(max_lag_s_, (wall_us - due_wall_us) * 1e-6);
  }
  push(buffer_, wall_now);
  take_checkpoint();
  if (at_end()) return end_round(buffer_.size());
  return Round{buffer_.size(), false, {}};
}

bool TrackingRun::can_seek_back() const noexcept { return log_ && !log_->full(); }

Result<std::optional<TrackingRun::Rewind>> TrackingRun::seek(std::int64_t t_us) {
  if (!options_.seekable) return Error{Errc::unsupported, "this run cannot seek (not a seekable replay)"};
  std::optional<Rewind> rewind;
  if (done_us_ != kNotStarted && t_us < done_us_) {
    if (log_->full())
      return Error{Errc::unsupported, "seek back: the frame log is full (re-open the source)"};
    // The newest checkpoint at or before the target (the first is at the start).
    auto it = std::upper_bound(checkpoints_.begin(), checkpoints_.end(), t_us,
                               [](std::int64_t t, const Checkpoint& c) { return t < c.done_us; });
    if (it != checkpoints_.begin()) --it;
    {
      const auto lock = lock_tracker();
      tracker_.restore(it->tracker);
    }
    log_pos_ = it->log_pos;
    done_us_ = it->done_us;
    ended_ = false;
    // Later checkpoints stay valid (same frames, same estimator) unless a
    // pose reset happened after this one: the re-run will not repeat it.
    const std::uint64_t resets = it->tracker.resets();
    checkpoints_.erase(std::find_if(it, checkpoints_.end(),
                                    [&](const Checkpoint& c) { return c.tracker.resets() != resets; }),
                       checkpoints_.end());
    rewind = Rewind{tracker_.steps(), tracker_.resets(), tracker_.first_frame_us(), done_us_};
  }
  options_.fast_forward_until_us = t_us;
  anchored_ = false;
  return rewind;
}

void TrackingRun::reset_pose(const Pose2& pose) {
  {
    const auto lock = lock_tracker();
    tracker_.reset_pose(pose);
  }
  // A checkpoint ahead of here was taken by a run that never got this reset:
  // restoring it would drop the reset while the caller's history keeps it.
  checkpoints_.erase(std::upper_bound(checkpoints_.begin(), checkpoints_.end(), done_us_,
                                      [](std::int64_t t, const Checkpoint& c) { return t < c.done_us; }),
                     checkpoints_.end());
}

Status TrackingRun::run(const std::function<bool(std::chrono::microseconds)>& wait) {
  for (;;) {
    auto r = round();
    if (!r) return std::move(r).error();
    if (r->ended) return {};
    if (!wait(r->wait)) return {};
  }
}

}  // namespace odomice
