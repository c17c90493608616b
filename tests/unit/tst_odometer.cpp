// SPDX-License-Identifier: MIT
// Unit tests of the robot runtime (odomice/odometer.hpp): an Odometer is an
// Estimator behind a worker thread, so on the same frames it must give the
// same poses bit for bit; what it adds (callback, polling, pacing, reset,
// errors at open) is checked here.
#include <QTemporaryDir>
#include <QTest>

#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include "odomice/odometer.hpp"
#include "odomice/recording.hpp"
#include "pose_algebra.hpp"

using namespace odomice;
using odomice::test::compose;
using odomice::test::inverse;

namespace {

std::string resource(const char* rel) { return std::string(ODOMICE_RESOURCES_DIR "/") + rel; }

// The paper's three mice, ideal (125 Hz, no jitter, no noise): the estimate's
// error against the truth is then quantisation and alignment only.
SimulatedRobot ideal_robot() {
  auto robot = load_simulated_robot(resource("mice/three-ideal-125hz.json"));
  if (!robot) qFatal("%s", robot.error().message.c_str());
  return *robot;
}

SimulationOptions arcs(double duration_s = 0.0) {  // 0: one 2.55 m pass, ~13 s
  SimulationOptions o;
  o.scenario = Scenario::arcs;
  o.seed = 7;
  o.noise = false;
  o.duration_s = duration_s;
  return o;
}

// A 0.1 m push: triangular speed profile at 0.25 m/s², 1.26 s of motion (and
// of frames), between 0.1 s of idle each side. (arcs always drive their whole 2.55 m pattern.)
SimulationOptions short_push() {
  SimulationOptions o;
  o.scenario = Scenario::forward;
  o.seed = 7;
  o.noise = false;
  o.distance_m = 0.1;
  o.push_speed_m_s = 0.2;
  o.idle_s = 0.1;
  return o;
}

OdometerOptions flat_out() {
  OdometerOptions o;
  o.real_time = false;
  return o;
}

// The Estimator run directly on a source: the reference for every test.
std::vector<Step> estimate(Source& source, const Calibration& calibration) {
  auto map = match_devices(calibration, source.devices());
  if (!map) qFatal("%s", map.error().message.c_str());
  Estimator estimator(calibration.mice, *map);
  std::vector<Step> steps;
  const StepCallback keep = [&steps](const Step& s) { steps.push_back(s); };
  if (Status st = for_each_frame(source, [&](const Frame& f) { estimator.push(f, keep); }); !st)
    qFatal("%s", st.error().message.c_str());
  estimator.finish(keep);
  return steps;
}

double distance_m(const Pose2& a, const Pose2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

QString describe(const Pose2& p) {
  return QStringLiteral("(%1, %2, %3)").arg(p.x_m, 0, 'g', 17).arg(p.y_m, 0, 'g', 17).arg(p.phi_rad, 0, 'g', 17);
}

struct Recorded {
  std::mutex mutex;
  std::vector<OdometryUpdate> updates;
};

}  // namespace

class TestOdometer : public QObject {
  Q_OBJECT

 private slots:
  void simulator_equals_estimator_and_truth() {
    const SimulatedRobot robot = ideal_robot();
    const Calibration calibration = calibration_of(robot);
    auto reference_source = make_simulator(robot, arcs());
    const std::vector<Step> reference = estimate(*reference_source, calibration);
    const std::vector<TimedPose> truth = reference_source->truth();
    QVERIFY(reference.size() > 1000);

    auto odometer = Odometer::open_simulator(calibration, robot, arcs(), flat_out());
    QVERIFY2(odometer, odometer ? "" : odometer.error().message.c_str());
    QVERIFY((*odometer)->start());
    const Status end = (*odometer)->wait();
    QVERIFY2(end, end ? "" : end.error().message.c_str());
    QVERIFY(!(*odometer)->running());

    const OdometryUpdate last = (*odometer)->latest();
    // Same frames, same estimator, same order: the very same doubles.
    QCOMPARE(last.steps, std::uint64_t(reference.size()));
    QCOMPARE(last.t_s, reference.back().t_s);
    QCOMPARE(last.pose.x_m, reference.back().pose.x_m);
    QCOMPARE(last.pose.y_m, reference.back().pose.y_m);
    QCOMPARE(last.pose.phi_rad, reference.back().pose.phi_rad);
    QCOMPARE(last.mice.size(), std::size_t(3));
    for (const MouseStatus& m : last.mice) {
      QVERIFY(m.frames > 100);
      QCOMPARE(m.health, MouseHealth::ok);
    }
    // Against the truth: ideal mice leave quantisation (1/64,000 m per count,
    // not accumulating: counts are cumulative) and the time alignment, which
    // docs/design.md#the-papers-method: 0.1 mm over this 2.6 m drive; 1 mm and 1 mrad
    // (1 mm across the 0.3 m between the mice) are issue #2's target.
    const Pose2 true_end = truth.back().pose;
    QVERIFY2(distance_m(last.pose, true_end) < 1e-3,
             qPrintable(describe(last.pose) + QStringLiteral(" vs truth ") + describe(true_end)));
    QVERIFY2(std::abs(wrap_angle(last.pose.phi_rad - true_end.phi_rad)) < 1e-3,
             qPrintable(describe(last.pose) + QStringLiteral(" vs truth ") + describe(true_end)));
  }

  void health_of_every_update_is_the_steps() {
    // four-one-faulty.json: mouse 3 reads 20 % long. Every update carries
    // the step's health per mouse with its reason, the sensor speeds, the
    // limit and the coasted flag — the estimator's, update for update.
    auto robot = load_simulated_robot(resource("mice/four-one-faulty.json"));
    QVERIFY2(robot, robot ? "" : robot.error().message.c_str());
    const Calibration calibration = calibration_of(*robot);
    SimulationOptions drive = arcs();
    drive.noise = true;
    auto reference_source = make_simulator(*robot, drive);
    const std::vector<Step> reference = estimate(*reference_source, calibration);

    auto odometer = Odometer::open_simulator(calibration, *robot, drive, flat_out());
    QVERIFY2(odometer, odometer ? "" : odometer.error().message.c_str());
    Recorded recorded;
    QVERIFY((*odometer)->start([&recorded](const OdometryUpdate& u) {
      std::lock_guard lock(recorded.mutex);
      recorded.updates.push_back(u);
    }));
    QVERIFY((*odometer)->wait());
    QCOMPARE(recorded.updates.size(), reference.size());
    std::size_t faulty_flagged = 0, fastest = 0;
    double top_speed_mps = 0.0;
    for (std::size_t s = 0; s < reference.size(); ++s) {
      const OdometryUpdate& u = recorded.updates[s];
      const Step& step = reference[s];
      QCOMPARE(u.coasted, step.coasted);
      QCOMPARE(u.mice.size(), std::size_t(4));
      for (std::size_t i = 0; i < u.mice.size(); ++i) {
        const MouseStatus& m = u.mice[i];
        QCOMPARE(m.health, step.health[i]);
        QCOMPARE(std::string(m.reason), std::string(explain(step.health[i])));
        QCOMPARE(m.sensor_speed_mps, step.sensor_speed_mps[i]);
        QCOMPARE(m.max_speed_mps, kDefaultMaxSensorSpeedMps);  // the file names no limit
        if (m.sensor_speed_mps > top_speed_mps) top_speed_mps = m.sensor_speed_mps, fastest = i;
      }
      if (u.mice[2].health != MouseHealth::ok) ++faulty_flagged;
    }
    qInfo("mouse 3 not ok in %zu of %zu updates; fastest sensor %.3f m/s (mouse %zu)", faulty_flagged,
          reference.size(), top_speed_mps, fastest + 1);
    QVERIFY2(faulty_flagged > reference.size() / 2, qPrintable(QString::number(faulty_flagged)));
    QVERIFY(top_speed_mps > 0.05);  // the speeds are filled in, not left at 0
    const OdometryUpdate last = (*odometer)->latest();
    QCOMPARE(std::string(last.mice[2].reason), std::string(explain(last.mice[2].health)));

    // The command line's override holds every mouse to one limit; before the
    // first step too (latest() of an odometer that did not start).
    OdometerOptions slow = flat_out();
    slow.estimator.max_sensor_speed_mps = 1.5;
    auto capped = Odometer::open_simulator(calibration, *robot, drive, slow);
    QVERIFY(capped);
    for (const MouseStatus& m : (*capped)->latest().mice) {
      QCOMPARE(m.max_speed_mps, 1.5);
      QCOMPARE(std::string(m.reason), std::string(explain(MouseHealth::ok)));
    }
    QVERIFY(!(*capped)->latest().coasted);
  }

  void corrections_of_the_past_are_reported() {
    // five-one-lifting.json: mouse 3 lifts off now and then; when the
    // estimator finds it lifted some steps after its last report it refits
    // those steps (Step::corrected). Every update says so, and the count
    // lets a poller that missed the step know.
    auto robot = load_simulated_robot(resource("mice/five-one-lifting.json"));
    QVERIFY2(robot, robot ? "" : robot.error().message.c_str());
    const Calibration calibration = calibration_of(*robot);
    SimulationOptions drive = arcs();
    drive.noise = true;
    auto reference_source = make_simulator(*robot, drive);
    const std::vector<Step> reference = estimate(*reference_source, calibration);
    auto odometer = Odometer::open_simulator(calibration, *robot, drive, flat_out());
    QVERIFY2(odometer, odometer ? "" : odometer.error().message.c_str());
    Recorded recorded;
    QVERIFY((*odometer)->start([&recorded](const OdometryUpdate& u) {
      std::lock_guard lock(recorded.mutex);
      recorded.updates.push_back(u);
    }));
    QVERIFY((*odometer)->wait());
    QCOMPARE(recorded.updates.size(), reference.size());
    std::uint64_t corrected = 0, lifted = 0;
    for (std::size_t s = 0; s < reference.size(); ++s) {
      corrected += reference[s].corrected ? 1 : 0;
      lifted += reference[s].health[2] == MouseHealth::silent ? 1 : 0;
      QCOMPARE(recorded.updates[s].corrected, reference[s].corrected);
      QCOMPARE(recorded.updates[s].corrections, corrected);
    }
    qInfo("%llu corrected steps, %llu steps with mouse 3 lifted", (unsigned long long)corrected,
          (unsigned long long)lifted);
    QVERIFY(lifted > 0);
    QCOMPARE((*odometer)->latest().corrections, corrected);
  }

  void recording_equals_estimator() {
    // The recording path: the simulator's frames written to a file, read back
    // by the odometer and by the estimator directly.
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("arcs.yaml")).toStdString();
    const SimulatedRobot robot = ideal_robot();
    {
      auto sim = make_simulator(robot, short_push());
      auto writer = RecordingWriter::create(path, sim->devices());
      QVERIFY(writer);
      QVERIFY(for_each_frame(*sim, [&](const Frame& f) { return (*writer)->write(f); }));
      QVERIFY((*writer)->close());
    }
    const Calibration calibration = calibration_of(robot);
    auto file = open_recording(path);
    QVERIFY(file);
    const std::vector<Step> reference = estimate(**file, calibration);

    auto odometer = Odometer::open_recording(calibration, path, flat_out());
    QVERIFY2(odometer, odometer ? "" : odometer.error().message.c_str());
    QVERIFY((*odometer)->start());
    QVERIFY((*odometer)->wait());
    const OdometryUpdate last = (*odometer)->latest();
    QCOMPARE(last.steps, std::uint64_t(reference.size()));
    QCOMPARE(last.pose.x_m, reference.back().pose.x_m);
    QCOMPARE(last.pose.y_m, reference.back().pose.y_m);
    QCOMPARE(last.pose.phi_rad, reference.back().pose.phi_rad);
  }

  void callback_and_polling_agree_in_real_time() {
    // A 1.5 s push replayed at its own pace, polled at ~50 Hz from this thread
    // while the callback records every update: each polled update is one the
    // callback saw (same step number, same values), and the replay takes the
    // stream's own time.
    const SimulatedRobot robot = ideal_robot();
    const Calibration calibration = calibration_of(robot);
    auto reference_source = make_simulator(robot, short_push());
    const std::vector<Step> reference = estimate(*reference_source, calibration);
    const double stream_s = reference.back().t_s - reference.front().t_s;

    auto odometer = Odometer::open_simulator(calibration, robot, short_push());
    QVERIFY(odometer);
    Recorded recorded;
    const auto t0 = std::chrono::steady_clock::now();
    QVERIFY((*odometer)->start([&recorded](const OdometryUpdate& u) {
      std::lock_guard lock(recorded.mutex);
      recorded.updates.push_back(u);
    }));
    QVERIFY(!(*odometer)->start());  // twice: refused
    std::vector<OdometryUpdate> polled;
    OdometryUpdate u;
    while ((*odometer)->running()) {
      (*odometer)->latest(u);
      if (u.steps > 0) polled.push_back(u);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    QVERIFY((*odometer)->wait());
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Paced: it cannot finish before the stream's span (minus one 20 ms sleep
    // of slack); a loaded machine only makes it later.
    // Still mice send nothing: the stream spans the push's 1.26 s of motion.
    QVERIFY2(stream_s > 1.2, qPrintable(QString::number(stream_s)));
    QVERIFY2(wall_s > stream_s - 0.02, qPrintable(QStringLiteral("%1 s for a %2 s stream").arg(wall_s).arg(stream_s)));

    QCOMPARE(recorded.updates.size(), reference.size());
    for (std::size_t i = 0; i < reference.size(); ++i) {
      QCOMPARE(recorded.updates[i].steps, std::uint64_t(i + 1));
      QCOMPARE(recorded.updates[i].pose.x_m, reference[i].pose.x_m);  // pacing changes nothing
      QCOMPARE(recorded.updates[i].pose.phi_rad, reference[i].pose.phi_rad);
    }
    // At least one poll per 100 ms of a loaded machine; every one matches.
    QVERIFY2(polled.size() >= std::size_t(stream_s * 10), qPrintable(QString::number(polled.size())));
    for (const OdometryUpdate& p : polled) {
      const OdometryUpdate& c = recorded.updates[p.steps - 1];
      QCOMPARE(p.t_s, c.t_s);
      QCOMPARE(p.pose.x_m, c.pose.x_m);
      QCOMPARE(p.pose.y_m, c.pose.y_m);
      QCOMPARE(p.pose.phi_rad, c.pose.phi_rad);
      QCOMPARE(p.mice.size(), c.mice.size());
      for (std::size_t m = 0; m < p.mice.size(); ++m) QCOMPARE(p.mice[m].residual_m, c.mice[m].residual_m);
    }
    const OdometryUpdate last = (*odometer)->latest();
    QCOMPARE(last.pose.x_m, recorded.updates.back().pose.x_m);
  }

  void reset_pose() {
    // A reset moves the frame the pose is counted in, nothing else: after a
    // reset to the origin at step r, step k's pose is P_r⁻¹ ∘ P_k of the
    // unreset run; after a start at T0, it is T0 ∘ P_k. 1e-9 m / rad: the
    // compositions round differently from the estimator's own sums (1e-16
    // relative per step, a few thousand steps on metre-sized poses).
    const SimulatedRobot robot = ideal_robot();
    const Calibration calibration = calibration_of(robot);
    auto reference_source = make_simulator(robot, arcs());
    const std::vector<Step> reference = estimate(*reference_source, calibration);
    const std::size_t r = reference.size() / 2;
    const Pose2 expected = compose(inverse(reference[r - 1].pose), reference.back().pose);

    auto odometer = Odometer::open_simulator(calibration, robot, arcs(), flat_out());
    QVERIFY(odometer);
    Odometer* o = odometer->get();
    QVERIFY(o->start([o, r](const OdometryUpdate& u) {
      if (u.steps == r) o->reset_pose();  // from the callback: applies before step r + 1
    }));
    QVERIFY(o->wait());
    const OdometryUpdate last = o->latest();
    QCOMPARE(last.resets, std::uint64_t(1));
    QVERIFY2(distance_m(last.pose, expected) < 1e-9, qPrintable(describe(last.pose) + QStringLiteral(" vs ") + describe(expected)));
    QVERIFY(std::abs(wrap_angle(last.pose.phi_rad - expected.phi_rad)) < 1e-9);

    // Before start(), from this thread: latest() shows it at once.
    const Pose2 start{1.0, -2.0, 0.5};
    auto second = Odometer::open_simulator(calibration, robot, arcs(), flat_out());
    QVERIFY(second);
    (*second)->reset_pose(start);
    QCOMPARE((*second)->latest().pose.x_m, 1.0);
    QCOMPARE((*second)->latest().steps, std::uint64_t(0));
    QVERIFY((*second)->start());
    QVERIFY((*second)->wait());
    const Pose2 moved = compose(start, reference.back().pose);
    const Pose2 got = (*second)->latest().pose;
    QVERIFY2(distance_m(got, moved) < 1e-9, qPrintable(describe(got) + QStringLiteral(" vs ") + describe(moved)));
    QVERIFY(std::abs(wrap_angle(got.phi_rad - moved.phi_rad)) < 1e-9);
  }

  void stop_ends_a_long_run() {
    // An hour of driving in real time: stop() must end it within a paced
    // sleep (20 ms), not at the stream's end; 2 s allows for a loaded machine.
    const SimulatedRobot robot = ideal_robot();
    auto odometer = Odometer::open_simulator(calibration_of(robot), robot, arcs(3600.0));
    QVERIFY(odometer);
    QVERIFY((*odometer)->start());
    QTRY_VERIFY_WITH_TIMEOUT((*odometer)->latest().steps > 10, 10000);
    const auto t0 = std::chrono::steady_clock::now();
    (*odometer)->stop();
    QVERIFY((*odometer)->wait());
    QVERIFY(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2));
    QVERIFY(!(*odometer)->running());
  }

  void errors_at_open() {
    const SimulatedRobot robot = ideal_robot();
    Calibration calibration = calibration_of(robot);

    auto missing = Odometer::open_recording(calibration, "/nonexistent/run.yaml");
    QVERIFY(!missing);
    QVERIFY2(missing.error().message.find("/nonexistent/run.yaml") != std::string::npos,
             missing.error().message.c_str());

    Calibration other = calibration;  // the simulator's ports are sim-1..3
    for (MouseModel& m : other.mice) m.device = DeviceRef{"usb-0000:00:14.0-9", "", ""};
    auto mismatch = Odometer::open_simulator(other, robot, arcs());
    QVERIFY(!mismatch);
    QCOMPARE(mismatch.error().code, Errc::device_mismatch);

    auto empty = Odometer::open_simulator(Calibration{}, robot, arcs());
    QVERIFY(!empty);
    QCOMPARE(empty.error().code, Errc::invalid_argument);

    OdometerOptions bad;
    bad.estimator.period_s = 0.5;
    auto period = Odometer::open_simulator(calibration, robot, arcs(), bad);
    QVERIFY(!period);
    QCOMPARE(period.error().code, Errc::invalid_argument);
    QVERIFY2(period.error().message.find("period_s") != std::string::npos, period.error().message.c_str());
  }
};

QTEST_GUILESS_MAIN(TestOdometer)
#include "tst_odometer.moc"
