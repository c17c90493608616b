// SPDX-License-Identifier: MIT
// Unit tests of the one tracking run (odomice/tracker.hpp, tracking_run.hpp):
// a Tracker is an Estimator with sinks, so on the same frames it must give
// the same steps bit for bit as the Estimator itself (the reference here);
// what it adds — sinks, checkpoints (seek), pose reset, the live idle rule,
// pacing and stopping — is checked one invariant at a time.
#include <QTest>

#include <chrono>
#include <cmath>
#include <thread>
#include <tuple>
#include <vector>

#include "odomice/simulator.hpp"
#include "odomice/tracking_run.hpp"
#include "pose_algebra.hpp"

using namespace odomice;
using odomice::test::compose;
using odomice::test::inverse;
using namespace std::chrono_literals;

namespace {

std::string resource(const char* rel) { return std::string(ODOMICE_RESOURCES_DIR "/") + rel; }

SimulatedRobot robot_of(const char* rel) {
  auto robot = load_simulated_robot(resource(rel));
  if (!robot) qFatal("%s", robot.error().message.c_str());
  return *robot;
}

SimulationOptions arcs(double duration_s) {
  SimulationOptions o;
  o.scenario = Scenario::arcs;
  o.seed = 11;
  o.duration_s = duration_s;
  return o;
}

std::vector<Frame> frames_of(Source& source) {
  std::vector<Frame> all;
  if (Status st = for_each_frame(source, [&](const Frame& f) { all.push_back(f); }); !st)
    qFatal("%s", st.error().message.c_str());
  return all;
}

// The reference: the Estimator fed directly, every frame, then finish().
std::vector<Step> estimate(const std::vector<Frame>& frames, const Calibration& calibration,
                           const std::vector<DeviceInfo>& devices) {
  auto map = match_devices(calibration, devices);
  if (!map) qFatal("%s", map.error().message.c_str());
  Estimator estimator(calibration.mice, *map);
  std::vector<Step> steps;
  const StepCallback keep = [&steps](const Step& s) { steps.push_back(s); };
  for (const Frame& f : frames) estimator.push(f, keep);
  estimator.finish(keep);
  return steps;
}

// Keeps everything a sink is told.
struct Recorder final : StepSink {
  std::vector<Frame> frames;
  std::vector<Step> steps;
  std::vector<std::int64_t> advances;
  int finishes = 0;
  void on_frame(const Frame& f) override { frames.push_back(f); }
  void on_step(const Step& s) override { steps.push_back(s); }
  void on_advance(std::int64_t t_us) override { advances.push_back(t_us); }
  void on_finish() override { ++finishes; }
};

bool same_pose(const Pose2& a, const Pose2& b) {
  return a.x_m == b.x_m && a.y_m == b.y_m && a.phi_rad == b.phi_rad;
}

QByteArray describe(const Pose2& p) {
  return QStringLiteral("(%1, %2, %3)").arg(p.x_m, 0, 'g', 17).arg(p.y_m, 0, 'g', 17).arg(p.phi_rad, 0, 'g', 17).toUtf8();
}

void compare_steps(const std::vector<Step>& got, const std::vector<Step>& want) {
  QCOMPARE(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    QCOMPARE(got[i].t_s, want[i].t_s);
    QVERIFY2(same_pose(got[i].pose, want[i].pose),
             describe(got[i].pose) + " vs " + describe(want[i].pose) + " at step " + QByteArray::number(qulonglong(i)));
    QCOMPARE(got[i].health, want[i].health);
  }
}

// A Source over frames held in memory (finite; optionally a live one that
// returns 0 until `frames` are set again).
class FramesSource final : public Source {
 public:
  FramesSource(std::vector<DeviceInfo> devices, std::vector<Frame> frames)
      : devices_(std::move(devices)), frames_(std::move(frames)) {}
  std::vector<DeviceInfo> devices() const override { return devices_; }
  Result<std::size_t> read(std::span<Frame> out) override {
    std::size_t n = 0;
    while (n < out.size() && next_ < frames_.size()) out[n++] = frames_[next_++];
    ++reads_;
    return n;
  }
  bool at_end() const override { return next_ >= frames_.size(); }
  std::string description() const override { return "frames in memory"; }
  int reads() const { return reads_; }

 private:
  std::vector<DeviceInfo> devices_;
  std::vector<Frame> frames_;
  std::size_t next_ = 0;
  int reads_ = 0;
};

struct Drive {
  Calibration calibration;
  std::vector<DeviceInfo> devices;
  std::vector<Frame> frames;
};

Drive drive(const char* mice, double duration_s) {
  const SimulatedRobot robot = robot_of(mice);
  auto source = make_simulator(robot, arcs(duration_s));
  Drive d{calibration_of(robot), source->devices(), {}};
  d.frames = frames_of(*source);
  return d;
}

// A drive, a Tracker on its calibration with a Recorder, and the drive's
// frames as a Source.
struct Bed {
  Bed(const char* mice, double duration_s, TrackerOptions options = {})
      : d(drive(mice, duration_s)), tracker(tracker_of(d, options)), source(d.devices, d.frames) {
    tracker.add_sink(r);
  }
  Bed(const Bed&) = delete;
  // The test's names for the parts: auto [d, tracker, r, source] = bed.parts();
  std::tuple<const Drive&, Tracker*, Recorder&, FramesSource&> parts() { return {d, &tracker, r, source}; }
  static Tracker tracker_of(const Drive& d, const TrackerOptions& options) {
    auto t = Tracker::create(d.calibration, d.devices, options);
    if (!t) qFatal("%s", t.error().message.c_str());
    return std::move(*t);
  }
  Drive d;
  Tracker tracker;
  Recorder r;
  FramesSource source;
};

}  // namespace

class TestTracker : public QObject {
  Q_OBJECT

 private slots:
  void parse_method_is_the_inverse_of_to_string() {
    for (Method m : {Method::twist, Method::paper}) {
      auto parsed = parse_method(to_string(m));
      QVERIFY(parsed);
      QCOMPARE(*parsed, m);
    }
    auto bad = parse_method("Paper");
    QVERIFY(!bad);
    QCOMPARE(bad.error().code, Errc::invalid_argument);
    QCOMPARE(QString::fromStdString(bad.error().message), QStringLiteral("method 'Paper': expected twist or paper"));
  }

  void sinks_get_every_frame_and_the_estimators_steps_data() {
    QTest::addColumn<QString>("mice");
    QTest::addColumn<double>("period_ms");
    QTest::addColumn<bool>("paper");
    QTest::newRow("default 4 mice, 10 ms") << QStringLiteral("mice/default.json") << 10.0 << false;
    QTest::newRow("one faulty, 1 ms") << QStringLiteral("mice/four-one-faulty.json") << 1.0 << false;
    QTest::newRow("3 ideal 125 Hz, paper") << QStringLiteral("mice/three-ideal-125hz.json") << 10.0 << true;
  }
  void sinks_get_every_frame_and_the_estimators_steps() {
    QFETCH(QString, mice);
    QFETCH(double, period_ms);
    QFETCH(bool, paper);
    const Drive d = drive(mice.toUtf8().constData(), 8.0);
    Calibration calibration = d.calibration;
    EstimatorOptions options;
    options.period_s = period_ms * 1e-3;
    options.method = paper ? Method::paper : Method::twist;
    // The reference with the same options.
    auto map = match_devices(calibration, d.devices);
    QVERIFY(map);
    Estimator estimator(calibration.mice, *map, options);
    std::vector<Step> want;
    const StepCallback keep = [&want](const Step& s) { want.push_back(s); };
    for (const Frame& f : d.frames) estimator.push(f, keep);
    estimator.finish(keep);
    QVERIFY(want.size() > 700);

    auto tracker = Tracker::create(calibration, d.devices, TrackerOptions{options});
    QVERIFY(tracker);
    Recorder a, b;  // two sinks see the same
    tracker->add_sink(a);
    tracker->add_sink(b);
    tracker->add_sink(a);  // once only
    FramesSource source(d.devices, d.frames);
    TrackingRun run(source, *tracker);
    QVERIFY(run.run([](std::chrono::microseconds) { return true; }));
    QVERIFY(run.ended());
    compare_steps(a.steps, want);
    compare_steps(b.steps, want);
    QCOMPARE(a.frames.size(), d.frames.size());
    QCOMPARE(a.finishes, 1);
    QVERIFY(a.advances.empty());  // not live: no idle rule
    QCOMPARE(tracker->steps(), std::uint64_t(want.size()));
    QCOMPARE(tracker->frames(), std::uint64_t(d.frames.size()));
    QVERIFY(same_pose(tracker->pose(), want.back().pose));
    // finish() is idempotent and the run stays ended.
    tracker->finish();
    QCOMPARE(a.finishes, 1);
    auto again = run.round();
    QVERIFY(again && again->ended && again->frames == 0);
    // Frames after the end are ignored.
    tracker->push(d.frames.back());
    QCOMPARE(a.frames.size(), d.frames.size());
  }

  void a_device_mapped_to_no_mouse_reaches_the_sinks_only() {
    Bed bed("mice/default.json", 3.0);
    auto [d, tracker, r, source] = bed.parts();
    const std::vector<Step> want = estimate(d.frames, d.calibration, d.devices);
    std::vector<Frame> with_stranger = d.frames;
    // A device a live source appended after the mapping: index beyond it.
    Frame stranger = d.frames[d.frames.size() / 2];
    stranger.device = std::uint32_t(d.devices.size() + 3);
    stranger.dx = 5000;
    with_stranger.insert(with_stranger.begin() + std::ptrdiff_t(d.frames.size() / 2), stranger);
    tracker->push(with_stranger);
    tracker->finish();
    compare_steps(r.steps, want);
    QCOMPARE(r.frames.size(), with_stranger.size());
  }

  void a_sink_that_asks_gets_the_provisional_pose_after_each_push() {
    Bed bed("mice/default.json", 3.0);
    auto [d, tracker, r, source] = bed.parts();
    struct Provisional final : StepSink {
      std::vector<TimedPose> poses;
      bool wants_provisional() const override { return true; }
      void on_step(const Step&) override {}
      void on_provisional(const TimedPose& p) override { poses.push_back(p); }
    } provisional;
    tracker->add_sink(provisional);
    constexpr std::size_t kChunk = 100;
    std::size_t pushes = 0;
    for (std::size_t i = 0; i < d.frames.size(); i += kChunk, ++pushes) {
      const std::size_t n = std::min(kChunk, d.frames.size() - i);
      tracker->push(std::span<const Frame>(d.frames.data() + i, n));
      // Exactly what the estimator says at once, stamped with the newest frame.
      const TimedPose now = tracker->provisional_pose();
      QCOMPARE(provisional.poses.back().t_s, now.t_s);
      QVERIFY(same_pose(provisional.poses.back().pose, now.pose));
      QCOMPARE(provisional.poses.back().t_s, d.frames[i + n - 1].t_us * 1e-6);
    }
    tracker->push(std::span<const Frame>());  // no frames: nothing new to tell
    QCOMPARE(provisional.poses.size(), pushes);
    QVERIFY(r.frames.size() == d.frames.size());  // the Recorder did not ask
  }

  void a_restored_checkpoint_gives_the_same_steps_again() {
    // A backward seek: restore the checkpoint, push the same frames again.
    Bed bed("mice/four-one-faulty.json", 10.0);
    auto [d, tracker, r, source] = bed.parts();
    const std::size_t half = d.frames.size() / 2;
    tracker->push(std::span<const Frame>(d.frames.data(), half));
    const Tracker::Checkpoint cp = tracker->checkpoint();
    const std::size_t steps_at_cp = r.steps.size();
    QCOMPARE(cp.steps(), std::uint64_t(steps_at_cp));
    QCOMPARE(cp.frames(), std::uint64_t(half));
    tracker->push(std::span<const Frame>(d.frames.data() + half, d.frames.size() - half));
    tracker->finish();
    const std::vector<Step> first(r.steps.begin() + std::ptrdiff_t(steps_at_cp), r.steps.end());
    QVERIFY(first.size() > 300);

    tracker->restore(cp);
    QVERIFY(!tracker->finished());  // a seek back after the end runs on
    QCOMPARE(tracker->steps(), std::uint64_t(steps_at_cp));
    r.steps.clear();
    tracker->push(std::span<const Frame>(d.frames.data() + half, d.frames.size() - half));
    tracker->finish();
    compare_steps(r.steps, first);
    // And the whole equals the estimator's own run.
    QCOMPARE(tracker->steps(), std::uint64_t(estimate(d.frames, d.calibration, d.devices).size()));
  }

  void reset_pose_moves_the_path_and_a_checkpoint_keeps_it() {
    Bed bed("mice/default.json", 8.0);
    auto [d, tracker, r, source] = bed.parts();
    const std::vector<Step> want = estimate(d.frames, d.calibration, d.devices);
    const std::size_t third = d.frames.size() / 3;
    tracker->push(std::span<const Frame>(d.frames.data(), third));
    const std::size_t at = r.steps.size();
    QVERIFY(at > 10);
    const Pose2 before = r.steps.back().pose;
    QVERIFY(same_pose(tracker->pose(), before));
    const Pose2 start{1.0, 0.5, 1.2};
    tracker->reset_pose(start);
    QCOMPARE(tracker->resets(), std::uint64_t(1));
    QVERIFY(same_pose(tracker->pose(), start));
    const Tracker::Checkpoint after_reset = tracker->checkpoint();
    tracker->push(std::span<const Frame>(d.frames.data() + third, d.frames.size() - third));
    tracker->finish();
    QCOMPARE(r.steps.size(), want.size());
    // Every later step is the reference's motion since the reset, from
    // `start`: start ∘ before⁻¹ ∘ q_j. Composition in a different order
    // rounds differently: 1e-9 m / rad is 10^6 ulps of these magnitudes and
    // far below one count (16 µm).
    const Pose2 offset = compose(start, inverse(before));
    for (std::size_t j = at; j < want.size(); ++j) {
      const Pose2 expect = compose(offset, want[j].pose);
      QVERIFY2(std::hypot(r.steps[j].pose.x_m - expect.x_m, r.steps[j].pose.y_m - expect.y_m) < 1e-9 &&
                   std::abs(wrap_angle(r.steps[j].pose.phi_rad - expect.phi_rad)) < 1e-9,
               describe(r.steps[j].pose) + " vs " + describe(expect));
    }
    // The checkpoint taken after the reset keeps it (a seek back there
    // must not lose the reset).
    tracker->restore(after_reset);
    QVERIFY(same_pose(tracker->pose(), start));
    QCOMPARE(tracker->resets(), std::uint64_t(1));
  }

  void the_live_idle_clock_is_the_newest_stamp_plus_wall_time_minus_the_margin() {
    const Drive d = drive("mice/default.json", 2.0);
    TrackerOptions live;
    live.live = true;
    auto tracker = Tracker::create(d.calibration, d.devices, live);
    QVERIFY(tracker);
    QCOMPARE(tracker->estimator_options().reorder_window_s, kLiveReorderWindowS);
    Recorder r;
    tracker->add_sink(r);
    const auto w0 = Tracker::WallClock::now();
    QVERIFY(!tracker->idle_now_us(w0));  // before the first motion frame
    tracker->advance_idle(w0);
    QVERIFY(r.advances.empty());

    // The motion, read in one go at w0; then the mice are still.
    tracker->push(d.frames, w0);
    std::int64_t newest = 0;
    for (const Frame& f : d.frames)
      if (f.kind == FrameKind::motion) newest = std::max(newest, f.t_us);
    const std::size_t moving_steps = r.steps.size();
    QCOMPARE(tracker->idle_now_us(w0).value(), newest - kLiveIdleMarginUs);
    QCOMPARE(tracker->idle_now_us(w0 + 300ms).value(), newest + 300'000 - kLiveIdleMarginUs);
    // Within the margin nothing closes that the frames did not close.
    tracker->advance_idle(w0 + 150ms);
    QCOMPARE(r.steps.size(), moving_steps);
    // 1 s of stillness: the steps up to newest + 1 s − margin − the
    // estimator's latency (max report period + reorder window) close, on the
    // 10 ms grid, showing no motion after the last counts.
    tracker->advance_idle(w0 + 1000ms);
    QCOMPARE(r.advances.back(), newest + 1'000'000 - kLiveIdleMarginUs);
    // (1000 − 200 ms margin − ≤ 13.5 ms latency − ≤ 10 ms of the open step) / 10 ms.
    QVERIFY2(r.steps.size() >= moving_steps + 77, QByteArray::number(qulonglong(r.steps.size() - moving_steps)));
    const double last_t = r.steps.back().t_s;
    QVERIFY2(last_t <= (newest + 1'000'000 - kLiveIdleMarginUs) * 1e-6 + 1e-9, QByteArray::number(last_t));
    QVERIFY2(last_t > (newest + 1'000'000 - kLiveIdleMarginUs - 30'000) * 1e-6, QByteArray::number(last_t));
    const Step& still = r.steps.back();
    QCOMPARE(still.twist.vx_m, 0.0);
    QCOMPARE(still.twist.vy_m, 0.0);
    QCOMPARE(still.twist.omega_rad, 0.0);

    // A source that declares a longer delivery latency holds the clock back by it.
    TrackerOptions remote = live;
    remote.delivery_latency_us = 350'000;
    auto late = Tracker::create(d.calibration, d.devices, remote);
    QVERIFY(late);
    late->push(d.frames, w0);
    QCOMPARE(late->idle_now_us(w0 + 500ms).value(), newest + 500'000 - 350'000);
    // ... and a shorter one than the margin does not shorten it.
    remote.delivery_latency_us = 20'000;
    auto quick = Tracker::create(d.calibration, d.devices, remote);
    QVERIFY(quick);
    quick->push(d.frames, w0);
    QCOMPARE(quick->idle_now_us(w0 + 500ms).value(), newest + 500'000 - kLiveIdleMarginUs);
    // A finite source has no idle rule.
    auto finite = Tracker::create(d.calibration, d.devices);
    QVERIFY(finite);
    finite->push(d.frames, w0);
    QVERIFY(!finite->idle_now_us(w0 + 500ms));
  }

  void stop_after_ends_the_run_there() {
    Bed bed("mice/default.json", 6.0);
    auto [d, tracker, r, source] = bed.parts();
    const std::int64_t first_us = d.frames.front().t_us;
    const std::int64_t stop_us = first_us + 2'500'000;
    std::vector<Frame> head;
    for (const Frame& f : d.frames)
      if (f.t_us <= stop_us) head.push_back(f);
    const std::vector<Step> want = estimate(head, d.calibration, d.devices);
    TrackingRunOptions options;
    options.stop_after_us = stop_us;
    TrackingRun run(source, *tracker, options);
    QVERIFY(run.run([](std::chrono::microseconds) { return true; }));
    compare_steps(r.steps, want);
    QCOMPARE(r.frames.size(), head.size());
    QCOMPARE(r.finishes, 1);
  }

  void a_paced_run_keeps_time_and_pauses() {
    // 1.2 s of driving at speed 4: ~0.3 s of wall time. Pacing only decides
    // when frames are pushed, never what the estimator makes of them.
    Bed bed("mice/three-ideal-125hz.json", 1.2);
    auto [d, tracker, r, source] = bed.parts();
    const double span_s = (d.frames.back().t_us - d.frames.front().t_us) * 1e-6;
    const std::vector<Step> want = estimate(d.frames, d.calibration, d.devices);
    TrackingRunOptions options;
    options.speed = 4.0;
    options.paused = true;
    TrackingRun run(source, *tracker, options);
    // Paused: nothing is read, the round says to wait.
    for (int i = 0; i < 3; ++i) {
      auto r0 = run.round();
      QVERIFY(r0 && r0->frames == 0 && !r0->ended);
      QCOMPARE(r0->wait, TrackingRun::kMaxPacedWait);
    }
    QCOMPARE(source.reads(), 0);
    run.set_paused(false);
    const auto t0 = std::chrono::steady_clock::now();
    Status st = run.run([](std::chrono::microseconds wait) {
      // Never asked to wait longer than the cap.
      if (wait > TrackingRun::kMaxPacedWait) return false;
      std::this_thread::sleep_for(wait);
      return true;
    });
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    QVERIFY(st);
    QVERIFY(run.ended());
    compare_steps(r.steps, want);
    // Not faster than the speed allows (minus one paced wait); slower only
    // by the scheduler: a loaded 2-core CI machine oversleeps a few ms per
    // wait, 0.5 s covers ~60 waits of 8 ms.
    QVERIFY2(wall_s >= span_s / 4.0 - 0.021, QByteArray::number(wall_s));
    QVERIFY2(wall_s <= span_s / 4.0 + 0.5, QByteArray::number(wall_s));
  }

  // --- Seekable runs (the GUI's replay) ------------------------------------

  void a_seek_back_replays_the_same_steps_from_a_checkpoint() {
    Bed bed("mice/four-one-faulty.json", 6.0);
    auto [d, tracker, r, source] = bed.parts();
    const std::int64_t t0 = d.frames.front().t_us;
    TrackingRunOptions options;  // as fast as possible
    options.seekable = true;
    options.checkpoint_every_s = 1.0;
    TrackingRun run(source, *tracker, options);
    QVERIFY(run.run([](std::chrono::microseconds) { return true; }));
    const std::vector<Step> first = r.steps;
    compare_steps(first, estimate(d.frames, d.calibration, d.devices));
    QVERIFY(run.checkpoints() >= 6);  // the start and one per second
    const int reads = source.reads();

    auto rewind = run.seek(t0 + 2'500'000);
    QVERIFY2(rewind, rewind ? "" : rewind.error().message.c_str());
    QVERIFY(rewind->has_value());
    const TrackingRun::Rewind back = **rewind;
    // The newest checkpoint at or before the target, one per second.
    QVERIFY2(back.done_us <= t0 + 2'500'000 && back.done_us > t0 + 1'400'000, QByteArray::number(qlonglong(back.done_us - t0)));
    QCOMPARE(tracker->steps(), back.steps);
    QCOMPARE(back.first_frame_us, t0);
    QVERIFY(!run.ended());
    // The re-run: from the checkpoint's step on, the same steps bit for bit,
    // from the frame log (the source is not read again: at most one read()
    // past the log, which finds the end).
    r.steps.clear();
    QVERIFY(run.run([](std::chrono::microseconds) { return true; }));
    QVERIFY2(source.reads() <= reads + 1, QByteArray::number(source.reads() - reads));
    compare_steps(r.steps, std::vector<Step>(first.begin() + std::ptrdiff_t(back.steps), first.end()));
    QCOMPARE(tracker->steps(), std::uint64_t(first.size()));
  }

  void a_paused_run_seeks_forward_and_shows_the_target() {
    Bed bed("mice/default.json", 4.0);
    auto [d, tracker, r, source] = bed.parts();
    const std::int64_t t0 = d.frames.front().t_us;
    TrackingRunOptions options;
    options.speed = 1.0;
    options.paused = true;
    options.seekable = true;
    TrackingRun run(source, *tracker, options);
    auto forward = run.seek(t0 + 2'000'000);
    QVERIFY(forward && !forward->has_value());  // nothing to go back to
    for (int i = 0; i < 200 && run.done_us() < t0 + 2'000'000; ++i) QVERIFY(run.round());
    QCOMPARE(run.done_us(), t0 + 2'000'000);
    // Every frame up to the target was pushed, none after it; still paused.
    std::size_t upto = 0;
    while (upto < d.frames.size() && d.frames[upto].t_us <= t0 + 2'000'000) ++upto;
    QCOMPARE(r.frames.size(), upto);
    auto idle = run.round();
    QVERIFY(idle && idle->frames == 0 && idle->wait == TrackingRun::kMaxPacedWait);
    QCOMPARE(r.frames.size(), upto);
  }

  void a_reset_survives_seeking_back_past_a_checkpoint_taken_after_it() {
    Bed bed("mice/default.json", 6.0);
    auto [d, tracker, r, source] = bed.parts();
    const std::int64_t t0 = d.frames.front().t_us;
    TrackingRunOptions options;
    options.seekable = true;
    options.checkpoint_every_s = 1.0;
    TrackingRun run(source, *tracker, options);
    auto to = [&](std::int64_t t_us) {
      QVERIFY(run.seek(t_us));
      for (int i = 0; i < 1000 && run.done_us() < t_us && !run.ended(); ++i) QVERIFY(run.round());
    };
    QVERIFY(run.run([](std::chrono::microseconds) { return true; }));  // pass 1, no reset
    // Back to 1.5 s, forward to 2.2 s, reset there: the checkpoints pass 1
    // took ahead of 2.2 s never saw the reset and are dropped.
    to(t0 + 1'500'000);
    to(t0 + 2'200'000);
    const std::size_t before_reset = run.checkpoints();
    run.reset_pose(Pose2{0.5, -0.25, 0.75});
    QVERIFY(run.checkpoints() < before_reset);
    const std::uint64_t reset_step = tracker->steps();
    r.steps.clear();
    QVERIFY(run.run([](std::chrono::microseconds) { return true; }));  // pass 2, with the reset
    const std::vector<Step> second = r.steps;
    // Back to 4.5 s: a checkpoint pass 2 took after the reset; re-running
    // from it gives pass 2's steps again, reset included.
    auto rewind = run.seek(t0 + 4'500'000);
    QVERIFY(rewind && rewind->has_value());
    QCOMPARE((*rewind)->resets, std::uint64_t(1));
    QVERIFY((*rewind)->steps > reset_step);
    r.steps.clear();
    QVERIFY(run.run([](std::chrono::microseconds) { return true; }));
    compare_steps(r.steps, std::vector<Step>(second.begin() + std::ptrdiff_t((*rewind)->steps - reset_step), second.end()));
    // Back before the reset: it is undone with the history after it.
    auto before = run.seek(t0 + 1'000'000);
    QVERIFY(before && before->has_value());
    QCOMPARE((*before)->resets, std::uint64_t(0));
  }

  void only_a_seekable_run_seeks() {
    const Drive d = drive("mice/default.json", 1.0);
    auto tracker = Tracker::create(d.calibration, d.devices);
    QVERIFY(tracker);
    FramesSource source(d.devices, d.frames);
    TrackingRun run(source, *tracker);
    auto r = run.seek(d.frames.front().t_us);
    QVERIFY(!r);
    QCOMPARE(r.error().code, Errc::unsupported);
    QVERIFY(!run.can_seek_back());
  }
};

QTEST_GUILESS_MAIN(TestTracker)
#include "tst_tracker.moc"
