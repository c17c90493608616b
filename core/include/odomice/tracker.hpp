// SPDX-License-Identifier: MIT
// odomice/tracker.hpp — one tracking run: frames in, steps out to sinks.
//
// Every program that turns mouse frames into poses does it through a
// Tracker: `odomice track` (file and live), `odomice serve`, the MCAP
// export, the Odometer runtime, UMBmark and the GUI's acquisition and batch
// runs. The Tracker is the only owner of an Estimator outside the
// estimator's own tests, so a timing or health rule lands in one place.
//
//  - Tracker: the engine. Frames are pushed in (with the wall-clock moment
//    they were read); each is handed to every sink's on_frame(), then to the
//    estimator; closed steps go to every sink's on_step(), and the
//    provisional pose after each push to the sinks that ask for it. It also
//    holds the live idle clock (below), pose reset and checkpoints (seek).
//  - TrackingRun (tracking_run.hpp): the loop that reads a Source into a
//    Tracker, paced (as fast as possible, real time × speed, paused) or live.
//
// The live idle rule (docs/design.md#live-idle-clock). Still mice send
// nothing, yet a robot's runtime must see steps saying it stands still, so
// a live run closes steps on the wall clock too. "Now" on the stream's clock
// is the newest motion stamp plus the steady-clock time since it was read
// (StreamClock: a lower bound of the stream time, whatever clock the stamps
// use), held back by
//    max(kLiveIdleMarginUs, the source's delivery_latency_us()).
// The margin keeps a step open for frames the reader has not handed over
// yet: the live reader thread descheduled on a loaded robot computer, USB
// delivering a burst late, a test bed's replay threads falling behind.
// Closing the step first would split one mouse's counts from the others'
// and fit a false rotation, which then turns the whole rest of the path.
// It costs next to nothing: while the robot moves, frames close the steps
// by themselves (~15 ms behind, one report period plus the reorder
// window); only the steps after the last counts — the end of a stop, at a
// few mm/s, well under a millimetre — and the empty steps of a robot
// standing still close that much later (provisional_pose() has every
// count at once). A remote stream adds its batching and network jitter
// through Source::delivery_latency_us().
//
// Not thread-safe: one thread pushes and asks (the Odometer and the GUI
// wrap it in their own locks).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/estimator.hpp"
#include "odomice/frame.hpp"
#include "odomice/mouse_model.hpp"
#include "odomice/pose.hpp"
#include "odomice/stream_clock.hpp"

namespace odomice {

// See the live idle rule above.
inline constexpr std::int64_t kLiveIdleMarginUs = 200'000;

// Receives what a Tracker produces. Every member has a default that does
// nothing but on_step(). Called on the pushing thread, in stream order.
class StepSink {
 public:
  virtual ~StepSink() = default;
  // Every frame pushed, before the estimator sees it (raw data: MCAP, serve,
  // a live trace, frame counters) — also frames of devices no mouse maps to.
  virtual void on_frame(const Frame& /*frame*/) {}
  // Every closed step; the reference is only valid during the call.
  virtual void on_step(const Step& step) = 0;
  // Live: the idle clock advanced the estimator to now_us (steps it closed
  // came through on_step() first).
  virtual void on_advance(std::int64_t /*now_us*/) {}
  // finish() ran; its steps came first. No more steps follow.
  virtual void on_finish() {}
  // A sink that returns true here also gets, after every push() that brought
  // frames, the provisional pose including them (Estimator::
  // provisional_pose(): at once, not time-aligned; what a robot's controller
  // wants). Asked once, when the sink is added.
  virtual bool wants_provisional() const { return false; }
  virtual void on_provisional(const TimedPose& /*pose*/) {}
};

struct TrackerOptions {
  EstimatorOptions estimator;
  // Frames arrive in real time by themselves (live mice, a robot's stream):
  // the estimator waits at least kLiveReorderWindowS for a mouse's frame
  // handed over after a later one of another mouse, and the idle rule
  // closes steps while no frames come.
  bool live = false;
  // Live: how much later than its stamp a frame of this stream may reach
  // the reader (Source::delivery_latency_us()); the idle clock is held back
  // by the larger of this and kLiveIdleMarginUs.
  std::int64_t delivery_latency_us = 0;
};

class Tracker {
 public:
  using WallClock = StreamClock::WallClock;

  // `device_to_mouse` maps Frame::device to an index into `mice` (-1:
  // ignored), as match_devices() returns it.
  Tracker(std::vector<MouseModel> mice, std::vector<int> device_to_mouse, TrackerOptions options = {});

  // The calibration's mice matched to `devices` (match_devices()).
  static Result<Tracker> create(const Calibration& calibration, const std::vector<DeviceInfo>& devices,
                                TrackerOptions options = {});

  Tracker(Tracker&&) noexcept;
  Tracker& operator=(Tracker&&) noexcept;
  ~Tracker();

  // Not owned; must outlive the Tracker (or be removed first).
  void add_sink(StepSink& sink);
  void remove_sink(StepSink& sink);

  // Frames in stream order (a live source: in order per device), read at
  // `read_at` (the idle clock learns the stream's time from them).
  void push(std::span<const Frame> frames, WallClock::time_point read_at);
  // Without the read moment: a finite source's frames (the idle clock is
  // only kept live; this saves a clock read per call when not live).
  void push(std::span<const Frame> frames) {
    push(frames, options_.live ? WallClock::now() : WallClock::time_point{});
  }
  void push(const Frame& frame) { push(std::span<const Frame>(&frame, 1)); }

  // Live runs: applies the idle rule at wall time `now` (after every read
  // round, with or without frames). Nothing before the first motion frame,
  // nothing for a finite source, nothing after finish().
  void advance_idle(WallClock::time_point now);
  void advance_idle() { advance_idle(WallClock::now()); }
  // The stream time the idle rule would advance to at `now` (nullopt before
  // the first motion frame or when not live).
  std::optional<std::int64_t> idle_now_us(WallClock::time_point now) const;

  // Ends the stream: the remaining steps, then every sink's on_finish().
  // Idempotent; push() after it is ignored.
  void finish();
  bool finished() const noexcept;

  // Moves the current pose (the next step integrates from it).
  void reset_pose(const Pose2& pose = {});

  Pose2 pose() const noexcept;                   // after the last closed step
  TimedPose provisional_pose() const noexcept;   // Estimator::provisional_pose()
  std::uint64_t steps() const noexcept;          // closed steps so far
  std::uint64_t frames() const noexcept;         // frames pushed so far
  std::uint64_t resets() const noexcept;         // reset_pose() calls so far
  std::int64_t first_frame_us() const noexcept;  // -1 before the first frame
  std::int64_t last_frame_us() const noexcept;   // newest stamp pushed, -1 before

  const std::vector<MouseModel>& mice() const noexcept;
  const std::vector<int>& device_to_mouse() const noexcept;
  const TrackerOptions& options() const noexcept;
  // The estimator options in use (live: with the live reorder window).
  const EstimatorOptions& estimator_options() const noexcept;

  // A checkpoint: the estimator's whole state and the counters. Restoring
  // it and pushing the same frames again gives exactly the same steps
  // (a backward seek). The sinks and the idle clock are not part of it.
  class Checkpoint {
   public:
    std::uint64_t steps() const noexcept { return counts_.steps; }
    std::uint64_t frames() const noexcept { return counts_.frames; }
    std::uint64_t resets() const noexcept { return counts_.resets; }
    std::int64_t last_frame_us() const noexcept { return counts_.last_frame_us; }

   private:
    friend class Tracker;
    struct Counts {
      std::uint64_t steps = 0, frames = 0, resets = 0;
      std::int64_t first_frame_us = -1, last_frame_us = -1;
      bool finished = false;
    };
    Checkpoint(Estimator e, Counts counts) : estimator_(std::move(e)), counts_(counts) {}
    Estimator estimator_;
    Counts counts_;
  };
  Checkpoint checkpoint() const;
  void restore(const Checkpoint& checkpoint);

 private:
  void deliver(const Step& step);
  void bind_callback();

  std::vector<int> device_to_mouse_;
  TrackerOptions options_;
  Estimator estimator_;
  std::vector<StepSink*> sinks_;
  std::vector<StepSink*> provisional_sinks_;  // those of sinks_ that want it
  StepCallback on_step_;  // deliver() on this Tracker: rebound when moved
  StreamClock clock_;
  Checkpoint::Counts counts_;  // what a checkpoint keeps besides the estimator
};

// A sink that calls a function per step (for a caller that needs nothing else).
template <class F>
class StepFunctionSink final : public StepSink {
 public:
  explicit StepFunctionSink(F f) : f_(std::move(f)) {}
  void on_step(const Step& step) override { f_(step); }

 private:
  F f_;
};

}  // namespace odomice
