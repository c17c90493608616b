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
#include <mutex>
#include <optional>
#include <vector>

#include "odomice/error.hpp"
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
  std::int64_t done_us_ = std::numeric_limits<std::int64_t>::min();  // paced: read up to here
  double max_lag_s_ = 0.0;
  bool ended_ = false;
};

}  // namespace odomice
