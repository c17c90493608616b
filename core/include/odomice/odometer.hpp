// SPDX-License-Identifier: MIT
// odomice/odometer.hpp — the robot runtime: calibrated mice in, robot pose out.
//
// The one header a robot's code needs. An Odometer owns a Source (the live
// mice, a recording or the built-in simulator), an Estimator and a worker
// thread that reads the source and turns its frames into poses. The robot's
// code either registers a callback (called once per estimator step, on the
// worker thread) or polls latest() from any thread (e.g. its 50 Hz control
// loop). Both see the same OdometryUpdate values.
//
//   #include <odomice/odometer.hpp>
//
//   auto calibration = odomice::load_calibration("robot.json");
//   if (!calibration) { /* calibration.error().message: one line */ }
//   auto odometer = odomice::Odometer::open_live(*calibration);
//   if (!odometer) { /* e.g. permission_denied: join the `input` group */ }
//   if (odomice::Status st = (*odometer)->start(); !st) { /* already started */ }
//   for (;;) {                                  // the robot's control loop
//     odomice::OdometryUpdate u = (*odometer)->latest();
//     use(u.pose.x_m, u.pose.y_m, u.pose.phi_rad);
//     if (u.coasted) slow_down();               // no mouse trusted: the pose is a guess
//     for (const auto& m : u.mice)              // why a mouse is left out, in words
//       if (m.health != odomice::MouseHealth::ok) log(m.reason);
//     if (!(*odometer)->running()) break;       // a recording ended, or an error
//   }
//   (*odometer)->stop();
//   odomice::Status why = (*odometer)->wait();  // the source's error, if any
//
// Frames and units (docs/design.md#frames-and-conventions): world pose
// (x, y, φ) in metres / radians, x forward, y left, φ counter-clockwise; it
// starts at (0, 0, 0) and reset_pose() moves it. Times are on the source's clock: CLOCK_MONOTONIC
// seconds for live mice, the file's clock for a recording, 1 s + elapsed for
// the simulator.
//
// Steps (EstimatorOptions::period_s, 10 ms by default) close a little after
// their end — live: ~15 ms (the mice's report period plus
// kLiveReorderWindowS), so the pose a 50 Hz loop reads is at most one step
// plus that latency old. While the robot stands still, live steps keep
// coming (zero motion), kLiveIdleMarginUs (200 ms) behind the wall clock
// (the live idle rule, odomice/tracker.hpp); recordings give steps only
// while the file has frames.
//
// Errors never throw: open_*() return them, and a failure while running (a
// read error) ends the worker; running() becomes false and wait() / status()
// return it. A mouse unplugged while running is not an error: its health
// becomes `removed`, the others go on, and it rejoins when plugged back into
// the same USB port. Warnings go through odomice::set_log_handler().
//
// Thread safety: every member function may be called from any thread, and
// latest() never waits for the estimator. The callback runs on the worker
// thread with the worker's lock held: keep it short, copy what you need; it
// may call latest(), reset_pose() and stop() (not wait()).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "odomice/calibration_file.hpp"
#include "odomice/error.hpp"
#include "odomice/estimator.hpp"
#include "odomice/frame.hpp"
#include "odomice/live_source.hpp"
#include "odomice/mouse_model.hpp"
#include "odomice/pose.hpp"
#include "odomice/simulator.hpp"
#include "odomice/source.hpp"

namespace odomice {

// Health of one calibrated mouse at the latest step.
struct MouseStatus {
  // ok / outlier / silent (lifted) / dropped / removed / saturated / noisy:
  // every state but ok leaves the mouse out of the step's fit.
  MouseHealth health = MouseHealth::ok;
  // explain(health): one plain sentence for a log line or a robot's UI
  // (static text, never null; no allocation per step).
  const char* reason = explain(MouseHealth::ok);
  double residual_m = 0.0;   // its disagreement with the fitted motion over the step
  bool outlier = false;      // left out of this step's fit by leave-one-out
  // The speed of its sensor over the floor that the step's motion implies,
  // m/s, and the limit it is held to (odomice/speed_limit.hpp): near the
  // limit its counts under-read and the mouse is `saturated`.
  double sensor_speed_mps = 0.0;
  double max_speed_mps = kDefaultMaxSensorSpeedMps;
  std::uint64_t frames = 0;  // motion frames received from it since open
};

// What the odometer knows after its latest step.
struct OdometryUpdate {
  double t_s = 0.0;               // end of the latest step, on the source's clock
  Pose2 pose;                     // world pose at t_s
  StepTwist twist;                // body motion during the latest step
  double step_s = 0.0;            // length of that step
  std::uint64_t steps = 0;        // steps so far (0: no step yet, pose is the start pose)
  std::uint64_t resets = 0;       // reset_pose() calls so far
  std::size_t fitted_mice = 0;    // mice the latest step's fit used
  // No mouse could be trusted in the latest step (all lifted, saturated,
  // unplugged...): the pose continued the last motion for up to kCoastS and
  // is a GUESS — a controller should slow down or re-localise, not steer by it.
  bool coasted = false;
  // The latest step refitted the past (a mouse was found lifted some steps
  // after its last report): the pose moved once by that correction. A 50 Hz
  // poller misses single steps: `corrections` counts them since open.
  bool corrected = false;
  std::uint64_t corrections = 0;
  std::vector<MouseStatus> mice;  // one per calibrated mouse, in calibration order
};

struct OdometerOptions {
  EstimatorOptions estimator;  // step length, method, outlier rejection
  // Recordings and the simulator: true replays them at their own pace (a
  // 10 s recording takes 10 s); false reads them as fast as possible.
  // Live mice are always real time.
  bool real_time = true;
  // Live mice: the nodes to open (e.g. "/dev/input/event5"). Empty: every
  // mouse whose USB port the calibration names (all mice when it names none).
  std::vector<std::string> live_nodes;
  LiveOptions live = [] {
    LiveOptions o;
    o.read_timeout = std::chrono::milliseconds(10);  // still mice: a step every ~10 ms
    return o;
  }();
};

class Odometer {
 public:
  using UpdateCallback = std::function<void(const OdometryUpdate&)>;

  // The calibrated mice, live (LiveSource). Fails when a mouse cannot be
  // opened (permission_denied names the `input` group and the udev rule),
  // when none of the calibrated ports is plugged in (not_found), or when
  // fewer than two devices match a calibrated mouse (device_mismatch; a
  // mouse that matches none is left out with a warning).
  static Result<std::unique_ptr<Odometer>> open_live(Calibration calibration,
                                                     OdometerOptions options = {});

  // A recording (libinput-record YAML or evemu), its devices matched to the
  // calibration by port, node, then order (docs/design.md#recordings).
  static Result<std::unique_ptr<Odometer>> open_recording(Calibration calibration,
                                                          const std::string& path,
                                                          OdometerOptions options = {});

  // The built-in simulator driving `robot` (e.g. load_simulated_robot() of
  // the calibration file, or default_simulated_robot()) through `simulation`.
  static Result<std::unique_ptr<Odometer>> open_simulator(Calibration calibration,
                                                          const SimulatedRobot& robot,
                                                          const SimulationOptions& simulation,
                                                          OdometerOptions options = {});

  // Any other Source. `live` marks a source whose frames arrive in real time
  // by themselves (no pacing; the clock is CLOCK_MONOTONIC).
  static Result<std::unique_ptr<Odometer>> open_source(Calibration calibration,
                                                       std::unique_ptr<Source> source,
                                                       OdometerOptions options = {}, bool live = false);

  ~Odometer();  // stop() + wait()
  Odometer(const Odometer&) = delete;
  Odometer& operator=(const Odometer&) = delete;

  // Starts the worker thread; `on_update` (may be empty) is then called after
  // every step. invalid_argument when already started.
  Status start(UpdateCallback on_update = {});

  // Asks the worker to stop (returns at once; idempotent). A finite source
  // stopped early does not flush its last steps.
  void stop();

  // Blocks until the worker has ended (a finite source's end, an error, or
  // stop()) and returns the error that ended it, if any. Not from the callback.
  Status wait();

  // True from start() until the worker ends.
  bool running() const;

  // The error that ended the worker (ok while running or after a clean end).
  Status status() const;

  // Thread-safe copy of the latest update (before the first step: the start
  // pose, steps == 0). The second form reuses `out`'s storage (no allocation).
  OdometryUpdate latest() const;
  void latest(OdometryUpdate& out) const;

  // Moves the current pose to `pose` (default: the origin). The next step
  // integrates from it; latest().pose shows it at once. Callable before
  // start() and from the callback.
  void reset_pose(const Pose2& pose = {});

  // What the source is ("live mice", "recording run1.yaml", ...), its
  // devices, and the calibration in use.
  std::string description() const;
  std::vector<DeviceInfo> devices() const;
  const Calibration& calibration() const;

  struct Impl;

 private:
  explicit Odometer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace odomice
