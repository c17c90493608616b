// SPDX-License-Identifier: MIT
// odomice/tracking_run.hpp — the loop that reads a Source into a Tracker.
//
// One round at a time, so every program keeps its own thread and its own
// way of waiting (a condition variable, a signal flag, a Qt timer):
//  - live (TrackerOptions::live): read() blocks up to the source's read
//    timeout; its frames are pushed with the moment they were read, then
//    the idle rule runs (tracker.hpp). Speed and pause do not apply.
//  - as fast as possible (speed <= 0): one read() per round.
//  - paced (speed > 0): "now" in stream time is the anchor + wall time ×
//    speed, anchored at the first frame and again at every speed change or
//    resume; a round pushes the frames due by then and says how long to
//    wait for the next one. Paused: nothing is read.
//  - seekable (TrackingRunOptions::seekable, finite sources): every frame
//    read is kept in a FrameLog and the Tracker is checkpointed every
//    checkpoint_every_s of stream time. seek(t) forward reads as fast as
//    possible up to t (also while paused, so a paused view shows the
//    target); backward it restores the newest checkpoint at or before t,
//    re-reads the frames from the log and fast-forwards to t: the same
//    steps, bit for bit, as the first time (docs/design.md#one-tracking-run).
//    A seekable run that ended waits for a seek back instead of being done.
// At the end of a finite source the round calls Tracker::finish() and
// reports ended. A source's error ends the run with that error.
//
// run() loops rounds with a caller-given wait; set_speed() / set_paused()
// are for the thread that runs the rounds (wrap them in your own lock or
// atomics when another thread asks; the GUI does).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame_log.hpp"
#include "odomice/paced_reader.hpp"
#include "odomice/source.hpp"
#include "odomice/tracker.hpp"

namespace odomice {

struct TrackingRunOptions {
  // Finite sources: stream seconds per wall second; <= 0 as fast as possible.
  double speed = 0.0;
  bool paused = false;
  // Frames stamped after this are not read (the run ends there, as at the
  // source's end: finish() flushes the steps up to the last frame pushed).
  std::int64_t stop_after_us = std::numeric_limits<std::int64_t>::max();
  // When set, held around every call into the Tracker (never around the
  // source's read()), so another thread may reset the pose meanwhile.
  std::mutex* tracker_mutex = nullptr;
  // Finite sources: keep the frames and checkpoints for seek() (memory:
  // FrameLog, 12 bytes a frame; one Estimator copy per checkpoint).
  bool seekable = false;
  double checkpoint_every_s = 10.0;
  // Seekable: read as fast as possible up to this stream time first (-1: no).
  std::int64_t fast_forward_until_us = -1;
};

class TrackingRun {
 public:
  using WallClock = Tracker::WallClock;
  // A paced round waits at most this long, so stop requests and speed
  // changes are answered quickly.
  static constexpr std::chrono::microseconds kMaxPacedWait{20'000};

  TrackingRun(Source& source, Tracker& tracker, TrackingRunOptions options = {});

  struct Round {
    std::size_t frames = 0;  // frames pushed in this round
    bool ended = false;      // the source ended (finish() done) or stop_after_us reached
    // Paced: time until the next frame is due (0: read again at once);
    // paused: kMaxPacedWait.
    std::chrono::microseconds wait{0};
  };
  Result<Round> round();

  // Rounds until the end or an error; between rounds `wait(duration)` is
  // called (it may sleep up to `duration` and returns false to stop early:
  // then finish() is NOT called, as a stopped Odometer does not flush).
  Status run(const std::function<bool(std::chrono::microseconds)>& wait);

  void set_speed(double speed);
  void set_paused(bool paused);

  // Seekable runs: go to stream time `t_us` (see above). A backward seek
  // returns what the run went back to (the tracker's steps, resets and
  // first frame there, and the stream time read up to): the caller drops
  // what it kept past that. Errc::unsupported when not seekable or, going
  // back, when the frame log is full (re-open the source instead).
  struct Rewind {
    std::uint64_t steps = 0, resets = 0;
    std::int64_t first_frame_us = -1, done_us = -1;
  };
  Result<std::optional<Rewind>> seek(std::int64_t t_us);
  bool can_seek_back() const noexcept;
  std::size_t checkpoints() const noexcept { return checkpoints_.size(); }
  // Stream time read up to (every frame at or before it was pushed).
  std::int64_t done_us() const noexcept { return done_us_; }

  // Tracker::reset_pose(), and the checkpoints ahead of here (taken before a
  // seek back by a run that never got this reset) are dropped.
  void reset_pose(const Pose2& pose = {});
  double speed() const noexcept { return options_.speed; }
  bool paused() const noexcept { return options_.paused; }
  bool ended() const noexcept { return ended_; }

  // Paced: the largest delay of a frame behind its due wall time so far.
  double max_lag_s() const noexcept { return max_lag_s_; }

 private:
  Result<Round> live_round();
  Result<Round> flat_out_round();
  Result<Round> paced_round();
  Round end_round(std::size_t frames);
  Result<std::optional<std::int64_t>> next_time_us();
  Status read_until(std::int64_t until_us);
  bool at_end();
  void take_checkpoint();
  std::unique_lock<std::mutex> lock_tracker() const;
  void push(std::span<const Frame> frames, WallClock::time_point read_at);

  Source& source_;
  Tracker& tracker_;
  TrackingRunOptions options_;
  std::vector<Frame> buffer_;
  std::optional<PacedReader> paced_;
  bool anchored_ = false;
  std::int64_t anchor_stream_us_ = 0;
  WallClock::time_point anchor_wall_;
  static constexpr std::int64_t kNotStarted = std::numeric_limits<std::int64_t>::min();
  std::int64_t done_us_ = kNotStarted;  // paced: read up to here
  double max_lag_s_ = 0.0;
  bool ended_ = false;

  // Seekable: the log, where the run reads in it (log_.size(): from the
  // source) and the checkpoints by done_us.
  struct Checkpoint {
    std::int64_t done_us;
    std::size_t log_pos;
    Tracker::Checkpoint tracker;
  };
  std::unique_ptr<FrameLog> log_;
  std::size_t log_pos_ = 0;
  std::vector<Checkpoint> checkpoints_;
};

}  // namespace odomice
