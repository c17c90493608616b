// SPDX-License-Identifier: MIT
// Calibration's lift-off and over-speed rejection against the simulator:
// healthy maneuvers of every kind over many seeds are never rejected (false
// rejections counted, 0 allowed), at the default speeds and slow ones.
// (Issue "Mice that fail the way real mice fail", item 3; the hand-made
// cases are in tst_calibration_tracking.)
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "all_frames.hpp"
#include "odomice/calibration_issue.hpp"
#include "odomice/calibration_solver.hpp"
#include "odomice/calibration_steps.hpp"
#include "odomice/simulator.hpp"

using namespace odomice;

namespace {

SimulatedRobot robot_from(const char* file) {
  auto r = load_simulated_robot(std::string(ODOMICE_RESOURCES_DIR "/mice/") + file);
  if (!r) qFatal("%s", r.error().message.c_str());
  return *r;
}

std::vector<int> identity(std::size_t k) {
  std::vector<int> v(k);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

ManeuverKind kind_of(Scenario s) {
  switch (s) {
    case Scenario::forward: return ManeuverKind::forward;
    case Scenario::lateral: return ManeuverKind::lateral;
    case Scenario::spin: return ManeuverKind::spin;
    default: return ManeuverKind::drive;
  }
}

// The longest silence between two reports of one mouse in `frames`, s.
double longest_silence_s(const std::vector<Frame>& frames, std::size_t mice) {
  std::vector<std::int64_t> last(mice, -1);
  double longest = 0.0;
  for (const Frame& f : frames) {
    if (f.kind != FrameKind::motion) continue;
    if (last[f.device] >= 0) longest = std::max(longest, double(f.t_us - last[f.device]) * 1e-6);
    last[f.device] = f.t_us;
  }
  return longest;
}

// first_s: the maneuver's first frame on the stream clock (its moments count from it).
Maneuver record(const SimulatedRobot& robot, const SimulationOptions& o, double* longest_s = nullptr,
                double* first_s = nullptr) {
  const auto sim = odomice::test::simulate_all(robot, o);
  if (longest_s) *longest_s = std::max(*longest_s, longest_silence_s(sim.frames, robot.mice.size()));
  if (first_s && !sim.frames.empty()) *first_s = double(sim.frames.front().t_us) * 1e-6;
  ManeuverRecorder rec(robot.mice.size(), identity(robot.mice.size()));
  for (const Frame& f : sim.frames) rec.push(f);
  const double value = o.scenario == Scenario::spin ? o.turns : o.distance_m;
  auto m = rec.finish(kind_of(o.scenario), value, to_string(o.scenario));
  if (!m) qFatal("%s", m.error().message.c_str());
  return *m;
}

// What `odomice calibrate` and the wizard know of simulated mice: udev's
// nominal DPI (the simulated devices report the mean of the axes).
CalibrationInput input_for(const SimulatedRobot& robot) {
  CalibrationInput in;
  const auto devices = make_simulator(robot, SimulationOptions{})->devices();
  for (const DeviceInfo& d : devices) {
    in.mice.push_back(DeviceRef{d.port, d.name, d.node});
    in.mouse_dpi.push_back(d.mouse_dpi);
  }
  return in;
}

}  // namespace

class TestCalibrationRejects : public QObject {
  Q_OBJECT
 private slots:
  // 10 seeds × every maneuver kind (and a square drive, which stops and
  // turns in place) × two robots, at the default speeds and crawling
  // (0.2 mm/s pushes, 0.002 rad/s spins): no maneuver is rejected.
  void healthy_maneuvers_are_never_rejected_data() {
    QTest::addColumn<QString>("mice");
    QTest::addColumn<bool>("slow");
    QTest::newRow("default robot") << QStringLiteral("default.json") << false;
    QTest::newRow("default robot, slow") << QStringLiteral("default.json") << true;
    QTest::newRow("default robot, USB stalls") << QStringLiteral("stalls") << false;
    QTest::newRow("three mice, 125 Hz") << QStringLiteral("three-ideal-125hz.json") << false;
    QTest::newRow("five general mice, with the fast drive") << QStringLiteral("five-general.json") << false;
  }
  void healthy_maneuvers_are_never_rejected() {
    QFETCH(QString, mice);
    QFETCH(bool, slow);
    // USB stalls: every mouse's reports held for 0.1 s about once a second,
    // then sent in one (longer than the 50 ms and 10-period bar; nothing lost).
    const bool stalls = mice == QStringLiteral("stalls");
    SimulatedRobot robot = robot_from(stalls ? "default.json" : mice.toLatin1().constData());
    for (SimulatedMouse& m : robot.mice)
      if (stalls) m.stall_rate_hz = 1.0, m.stall_s = 0.1;
    CalibrationInput in = input_for(robot);
    // Its sensors track to 3 m/s and its calibration says so: the fast
    // drive (1.6 m/s, 5 rad/s) is within their limits.
    const bool fast = mice == QStringLiteral("five-general.json");
    if (fast) in.reference = calibration_of(robot);
    int maneuvers = 0, rejected = 0;
    double longest_s = 0.0;
    QString why;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      for (Scenario s : {Scenario::forward, Scenario::lateral, Scenario::spin, Scenario::arcs, Scenario::square,
                         Scenario::fast}) {
        if (slow && (s == Scenario::arcs || s == Scenario::square)) continue;
        if (!fast && s == Scenario::fast) continue;
        SimulationOptions o;
        o.scenario = s;
        o.seed = seed;
        if (slow) {  // a 125 Hz mouse then reports every ~80 ms (13 counts/s), the others as rarely
          o.distance_m = 0.005;
          o.push_speed_m_s = 0.0002;
          o.turns = 0.005;
          o.spin_rate_rad_s = 0.002;
        }
        const Maneuver m = record(robot, o, &longest_s);
        const auto issues = maneuver_tracking_issues(in, m);
        ++maneuvers;
        if (!issues.empty()) {
          ++rejected;
          why += QStringLiteral("seed %1: %2\n").arg(seed).arg(QString::fromStdString(issues.front().message));
        }
      }
    }
    qInfo("%s: %d of %d healthy maneuvers rejected; longest silence of a mouse %.0f ms", qPrintable(mice), rejected,
          maneuvers, longest_s * 1e3);
    QVERIFY2(rejected == 0, qPrintable(why));
    // Crawling or stalled, the silences the rule looks at do occur (over 10
    // periods of 125 Hz): they pass because counts are compared, not for
    // want of them.
    if (slow || stalls) QVERIFY2(longest_s > 0.08, qPrintable(QString::number(longest_s)));
  }

  // A mouse lifting off for 0.3 s during the motion of each maneuver kind,
  // 10 seeds (the mouse and the moment vary): every one rejected, naming
  // that mouse, the moment within ±50 ms of the simulator's truth.
  void lift_off_is_rejected_data() {
    QTest::addColumn<int>("scenario");
    QTest::addColumn<double>("first_lift_s");  // stream clock; + 0.4 s per seed
    QTest::newRow("forward push") << int(Scenario::forward) << 1.6;
    QTest::newRow("lateral push") << int(Scenario::lateral) << 1.6;
    QTest::newRow("spin") << int(Scenario::spin) << 2.0;
    QTest::newRow("free drive (arcs)") << int(Scenario::arcs) << 2.0;
  }
  void lift_off_is_rejected() {
    QFETCH(int, scenario);
    QFETCH(double, first_lift_s);
    const SimulatedRobot healthy = robot_from("default.json");
    const CalibrationInput in = input_for(healthy);
    double worst_error_s = 0.0;
    int detected = 0;
    QString misses;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      SimulatedRobot robot = healthy;
      const std::size_t mouse = seed % robot.mice.size();
      const double lift_s = first_lift_s + 0.4 * double(seed);
      robot.mice[mouse].lift_offs = {LiftOff{lift_s, 0.3}};
      SimulationOptions o;
      o.scenario = static_cast<Scenario>(scenario);
      o.seed = seed;
      double first_s = 0.0;
      const Maneuver m = record(robot, o, nullptr, &first_s);
      const auto issues = maneuver_tracking_issues(in, m);
      const auto hit = std::find_if(issues.begin(), issues.end(), [&](const CalibrationIssue& i) { return i.mouse == mouse; });
      if (issues.size() != 1 || hit == issues.end() || hit->code != CalibrationIssueCode::lifted_mouse) {
        misses += QStringLiteral("seed %1, mouse %2 at %3 s: %4 issue(s) %5\n")
                      .arg(seed).arg(mouse + 1).arg(lift_s).arg(issues.size())
                      .arg(issues.empty() ? QString() : QString::fromStdString(issues.front().message));
        continue;
      }
      ++detected;
      const double error_s = *hit->at_s - (lift_s - first_s);
      worst_error_s = std::max(worst_error_s, std::abs(error_s));
      const QString name = QStringLiteral("mouse %1 (sim-%1) lifted off at").arg(mouse + 1);
      QVERIFY2(QString::fromStdString(hit->message).contains(name), hit->message.c_str());
    }
    qInfo("%s: %d of 10 lift-offs found, moment off by at most %.1f ms", to_string(static_cast<Scenario>(scenario)),
          detected, worst_error_s * 1e3);
    QVERIFY2(detected == 10, qPrintable(misses));
    QVERIFY2(worst_error_s <= 0.050, qPrintable(QString::number(worst_error_s)));
  }

  // Random lift-offs while driving (five-one-lifting.json: mouse 3, 125 Hz,
  // 0.4 per second, 0.1–0.5 s each), 5 drives of 60 s: each lift-off is
  // found as a gap of that mouse beginning within 50 ms of it.
  void random_lift_offs_in_drives_are_found() {
    const SimulatedRobot robot = robot_from("five-one-lifting.json");
    CalibrationInput in = input_for(robot);
    in.reference = calibration_of(robot);
    int lifts = 0, found = 0;
    double worst_error_s = 0.0;
    QString misses;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      SimulationOptions o;
      o.scenario = Scenario::arcs;
      o.seed = seed;
      o.duration_s = 60.0;
      double first_s = 0.0;
      const Maneuver m = record(robot, o, nullptr, &first_s);
      QVERIFY(!maneuver_tracking_issues(in, m).empty());
      for (const FaultInterval& f : simulated_faults(robot, o)) {
        if (f.kind != SimulatedFault::lifted) continue;
        ++lifts;
        const double truth_s = double(f.begin_us) * 1e-6 - first_s;
        const auto g = std::find_if(m.gaps.begin(), m.gaps.end(), [&](const TrackingGap& gap) {
          return gap.mouse == f.mouse && std::abs(gap.begin_s - truth_s) <= 0.050;
        });
        if (g == m.gaps.end()) {
          misses += QStringLiteral("seed %1: %2 s for %3 s\n").arg(seed).arg(truth_s).arg(double(f.end_us - f.begin_us) * 1e-6);
          continue;
        }
        ++found;
        worst_error_s = std::max(worst_error_s, std::abs(g->begin_s - truth_s));
      }
    }
    qInfo("random lift-offs in 5 x 60 s drives: %d of %d found, moment off by at most %.1f ms", found, lifts,
          worst_error_s * 1e3);
    QVERIFY(lifts >= 50);
    QVERIFY2(found == lifts, qPrintable(misses));
  }

  // A push faster than a mouse's true tracking limit (it under-reads from
  // 0.9 × and sends nothing past it): rejected as over-speed naming that
  // mouse, with the limit from the previous calibration (0.3 m/s here, a
  // push at 0.5 m/s), or the default 0.7 m/s (a push at 1 m/s; the mice
  // without a limit in the simulator are over the default one by their own
  // counts, and say so too).
  void too_fast_push_is_rejected_data() {
    QTest::addColumn<bool>("previous");
    QTest::newRow("limit from the previous calibration") << true;
    QTest::newRow("default limit") << false;
  }
  void too_fast_push_is_rejected() {
    QFETCH(bool, previous);
    const SimulatedRobot healthy = robot_from("default.json");
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      SimulatedRobot robot = healthy;
      const std::size_t mouse = seed % robot.mice.size();
      CalibrationInput in = input_for(robot);
      SimulationOptions o;
      o.scenario = Scenario::forward;
      o.seed = seed;
      if (previous) {
        for (auto& m : robot.mice) m.max_speed_mps = 3.0;
        robot.mice[mouse].max_speed_mps = 0.3;
        Calibration cal = calibration_of(robot);
        for (auto& m : cal.mice) m.max_speed_mps = 3.0;
        cal.mice[mouse].max_speed_mps = 0.3;
        in.reference = cal;
        o.push_speed_m_s = 0.5;
        o.accel_m_s2 = 1.0;
      } else {
        robot.mice[mouse].max_speed_mps = kDefaultMaxSensorSpeedMps;
        o.push_speed_m_s = 1.0;
        o.accel_m_s2 = 2.0;
      }
      double first_s = 0.0;
      const Maneuver m = record(robot, o, nullptr, &first_s);
      const auto issues = maneuver_tracking_issues(in, m);
      if (previous) QCOMPARE(issues.size(), std::size_t(1));
      else QCOMPARE(issues.size(), robot.mice.size());
      const auto hit = std::find_if(issues.begin(), issues.end(), [&](const CalibrationIssue& i) { return i.mouse == mouse; });
      QVERIFY(hit != issues.end());
      QCOMPARE(hit->code, CalibrationIssueCode::over_speed_mouse);
      const QString text = QString::fromStdString(hit->message);
      const QString limit = previous ? QStringLiteral("0.30") : QStringLiteral("0.70");
      QVERIFY2(text.contains(QStringLiteral("mouse %1 (sim-%1) lost track at").arg(mouse + 1)) &&
                   text.contains(QStringLiteral("above its tracking limit of %1 m/s").arg(limit)) &&
                   text.contains(QStringLiteral("drive slower (below %1 m/s)").arg(limit)),
               qPrintable(text));
      // The moment: when its speed passed the limit (the simulator's
      // over-speed interval begins at 0.9 × it, ~0.03 s before at 1 m/s²).
      const auto faults = simulated_faults(robot, o);
      const auto truth = std::find_if(faults.begin(), faults.end(), [&](const FaultInterval& f) {
        return f.mouse == mouse && f.kind == SimulatedFault::over_speed;
      });
      QVERIFY(truth != faults.end());
      const double error_s = *hit->at_s - (double(truth->begin_us) * 1e-6 - first_s);
      QVERIFY2(std::abs(error_s) < 0.1, qPrintable(QString::number(error_s)));
    }
  }

  // The solver on simulated maneuvers: a lift-off in the forward push fails
  // the solve naming the mouse; in the lateral push the calibration is made
  // without it.
  void solver_leaves_out_the_lifted_maneuver() {
    const SimulatedRobot healthy = robot_from("default.json");
    SimulatedRobot lifting = healthy;
    lifting.mice[2].lift_offs = {LiftOff{3.0, 0.3}};
    auto make = [](const SimulatedRobot& r, Scenario s, std::uint64_t seed) {
      SimulationOptions o;
      o.scenario = s;
      o.seed = seed;
      return record(r, o);
    };
    CalibrationInput in = input_for(healthy);
    in.maneuvers = {make(lifting, Scenario::forward, 1), make(healthy, Scenario::lateral, 2),
                    make(healthy, Scenario::spin, 3)};
    auto issue = check_calibration_input(in);
    QVERIFY(issue && issue->code == CalibrationIssueCode::lifted_in_required && issue->mouse == std::size_t(2));
    QVERIFY(!solve_calibration(in).ok());
    in.maneuvers[0] = make(healthy, Scenario::forward, 1);
    in.maneuvers[1] = make(lifting, Scenario::lateral, 2);
    auto r = solve_calibration(in);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
    QVERIFY(!r->residuals[1].used && r->axes_tied);
  }

  // The step machine (what the wizard binds to): a recorded forward push in
  // which mouse 3 lifted off has that issue at once, before any solve; a
  // solve over it fails with the solve error naming the step to redo.
  void steps_say_which_maneuver_to_redo() {
    SimulatedRobot robot = robot_from("default.json");
    robot.mice[2].lift_offs = {LiftOff{3.0, 0.3}};
    const auto devices = make_simulator(robot, SimulationOptions{})->devices();
    CalibrationSteps steps(devices, std::nullopt, "/nonexistent/never-written.json");
    QVERIFY(steps.choose_mice({0, 1, 2, 3}).ok());
    for (Scenario s : {Scenario::forward, Scenario::spin}) {
      QVERIFY(steps.start().ok());
      SimulationOptions o;
      o.scenario = s;
      for (const Frame& f : odomice::test::simulate_all(robot, o).frames) steps.push(f);
      QVERIFY(steps.stop(s == Scenario::spin ? 1.0 : 0.55).ok());
      if (s == Scenario::forward) {
        const auto issues = steps.tracking_issues(CalibrationStep::forward);
        QCOMPARE(issues.size(), std::size_t(1));
        QCOMPARE(issues[0].code, CalibrationIssueCode::lifted_mouse);
        QVERIFY2(issues[0].message.find("mouse 3 (sim-3) lifted off at") != std::string::npos, issues[0].message.c_str());
      }
      QVERIFY(steps.next().ok());
    }
    QVERIFY(steps.skip().ok() && steps.skip().ok());
    QVERIFY(!steps.solve().ok());
    QVERIFY(steps.solve_error().has_value());
    QVERIFY(steps.solve_error()->maneuver == ManeuverKind::forward || steps.solve_error()->maneuver == ManeuverKind::spin);
    QVERIFY(steps.solve_error()->code == CalibrationIssueCode::lifted_in_required);
  }
};

QTEST_GUILESS_MAIN(TestCalibrationRejects)
#include "tst_calibration_rejects.moc"
