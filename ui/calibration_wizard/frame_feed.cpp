// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/frame_feed.hpp"

namespace odomice::ui {

FrameFeed::FrameFeed(std::unique_ptr<Source> source, bool live, double speed, QObject* parent)
    : QObject(parent), source_(std::move(source)), live_(live), speed_(speed) {
  timer_.setInterval(kTickMs);
  connect(&timer_, &QTimer::timeout, this, &FrameFeed::tick);
}

FrameFeed::~FrameFeed() = default;

void FrameFeed::start() {
  if (live_) {
    buffer_.resize(4096);
    timer_.start();
    return;
  }
  paced_.emplace(*source_);
  if (speed_ <= 0) {  // as fast as possible, now
    std::vector<Frame> all;
    Status st = paced_->read_until(INT64_MAX, all);
    if (st && !all.empty() && on_frames_) on_frames_(all);
    return end(st);
  }
  auto first = paced_->peek_time_us();
  if (!first) return end(first.error());
  anchor_us_ = first->value_or(0);
  wall_.start();
  timer_.start();
}

void FrameFeed::stop() { timer_.stop(); }

void FrameFeed::tick() {
  if (live_) {
    for (;;) {  // what the reader thread queued; never waits (read_timeout 0)
      auto n = source_->read(buffer_);
      if (!n) return end(n.error());
      if (*n == 0) break;
      if (on_frames_) on_frames_(std::span<const Frame>(buffer_.data(), *n));
      if (*n < buffer_.size()) break;
    }
    return;
  }
  std::vector<Frame> frames;
  const auto until = anchor_us_ + std::int64_t(double(wall_.nsecsElapsed()) / 1e3 * speed_);
  Status st = paced_->read_until(until, frames);
  if (st && !frames.empty() && on_frames_) on_frames_(frames);
  if (!st || paced_->at_end()) end(st);
}

void FrameFeed::end(const Status& status) {
  timer_.stop();
  if (on_end_) on_end_(status);
}

}  // namespace odomice::ui
