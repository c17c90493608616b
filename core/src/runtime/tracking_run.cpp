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
// Stream time per round when a paced run is switched to as fast as possible.
constexpr std::int64_t kUnpacedChunkUs = 50'000;

}  // namespace

TrackingRun::TrackingRun(Source& source, Tracker& tracker, TrackingRunOptions options)
    : source_(source), tracker_(tracker), options_(options) {
  if (!tracker_.options().live && options_.speed > 0) paced_.emplace(source_);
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
  if (ended_) return Round{0, true, {}};
  if (tracker_.options().live) return live_round();
  if (options_.paused) return Round{0, false, kMaxPacedWait};
  if (options_.speed > 0 || paced_) {
    // Once paced, always through the PacedReader: it may hold a frame back.
    if (!paced_) paced_.emplace(source_);
    if (options_.speed > 0) return paced_round();
    // Speed changed to "as fast as possible" after pacing: the reader may
    // hold a frame back, so go on through it, a bounded chunk of stream
    // time per round (stop and pause are answered quickly).
    auto next = paced_->peek_time_us();
    if (!next) return std::move(next).error();
    if (!next->has_value() || **next > options_.stop_after_us) return end_round(0);
    const std::int64_t until_us = std::min(options_.stop_after_us, **next + kUnpacedChunkUs);
    buffer_.clear();
    if (Status st = paced_->read_until(until_us, buffer_); !st) return std::move(st).error();
    done_us_ = std::max(done_us_, until_us);
    push(buffer_, WallClock::now());
    if (paced_->at_end()) return end_round(buffer_.size());
    return Round{buffer_.size(), false, {}};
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

Result<TrackingRun::Round> TrackingRun::paced_round() {
  auto next = paced_->peek_time_us();
  if (!next) return std::move(next).error();
  if (!next->has_value()) return end_round(0);
  const std::int64_t next_us = **next;
  if (next_us > options_.stop_after_us) return end_round(0);
  const auto wall_now = WallClock::now();
  if (!anchored_) {
    // The replay (re)starts now: at the first frame, or where it was.
    anchor_stream_us_ = done_us_ == std::numeric_limits<std::int64_t>::min() ? next_us : done_us_;
    anchor_wall_ = wall_now;
    anchored_ = true;
  }
  const double wall_us = std::chrono::duration<double, std::micro>(wall_now - anchor_wall_).count();
  const std::int64_t now_us = anchor_stream_us_ + std::int64_t(wall_us * options_.speed);
  if (next_us > now_us) {
    const auto wait_us = std::int64_t(std::ceil(double(next_us - now_us) / options_.speed));
    return Round{0, false, std::min(std::chrono::microseconds(wait_us), kMaxPacedWait)};
  }
  std::vector<Frame>& frames = buffer_;
  frames.clear();
  const std::int64_t until_us = std::min(now_us, options_.stop_after_us);
  if (Status st = paced_->read_until(until_us, frames); !st) return std::move(st).error();
  done_us_ = std::max(done_us_, until_us);
  if (!frames.empty()) {
    // The oldest frame read is the latest against its due time.
    const double due_wall_us = double(frames.front().t_us - anchor_stream_us_) / options_.speed;
    max_lag_s_ = std::max(max_lag_s_, (wall_us - due_wall_us) * 1e-6);
  }
  push(frames, wall_now);
  if (paced_->at_end()) return end_round(frames.size());
  return Round{frames.size(), false, {}};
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
