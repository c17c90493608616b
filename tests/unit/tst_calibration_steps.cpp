// SPDX-License-Identifier: MIT
// The guided calibration step machine, one transition at a time, fed by the
// simulator through the Source interface (frames pushed as a GUI would).
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "odomice/calibration_file.hpp"
#include "odomice/calibration_steps.hpp"
#include "odomice/simulator.hpp"

using namespace odomice;

Q_DECLARE_METATYPE(odomice::CalibrationIssueCode)

namespace {

SimulatedRobot robot() {
  auto r = load_simulated_robot(ODOMICE_RESOURCES_DIR "/mice/default.json");
  if (!r) qFatal("%s", r.error().message.c_str());
  return *r;
}

std::vector<DeviceInfo> devices_of(const SimulatedRobot& r) {
  SimulationOptions o;
  return make_simulator(r, o)->devices();
}

// Pushes a whole simulated scenario into the machine.
void feed(CalibrationSteps& steps, const SimulatedRobot& r, Scenario scenario, double value = 0.55,
          double turns = 1.0) {
  SimulationOptions o;
  o.scenario = scenario;
  o.distance_m = value;
  o.turns = turns;
  auto source = make_simulator(r, o);
  std::vector<Frame> buf(4096);
  for (;;) {
    auto n = source->read(buf);
    QVERIFY(n.ok());
    if (*n == 0) break;
    for (std::size_t i = 0; i < *n; ++i) steps.push(buf[i]);
  }
}

// From the mice chosen to the solve step the shortest way: the push (PUSH_M
// typed) and one spin recorded, the lateral push and the free drive
// skipped. False when a step refused.
bool push_and_spin_to_solve(CalibrationSteps& s, const SimulatedRobot& r, double push_m) {
  for (auto [scenario, value] : {std::pair{Scenario::forward, push_m}, {Scenario::spin, 1.0}}) {
    if (!s.start().ok()) return false;
    feed(s, r, scenario);
    if (!s.stop(value).ok() || !s.next().ok()) return false;
  }
  return s.skip().ok() && s.skip().ok();
}

std::vector<std::size_t> all_mice() { return {0, 1, 2, 3}; }

}  // namespace

class TestCalibrationSteps : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string file() const { return dir_.filePath(QStringLiteral("cal.json")).toStdString(); }

 private slots:
  void starts_at_choose_mice_and_refuses_other_steps() {
    CalibrationSteps s(devices_of(robot()), std::nullopt, file());
    QCOMPARE(s.step(), CalibrationStep::choose_mice);
    QVERIFY(!s.start().ok());
    QVERIFY(!s.next().ok());
    QVERIFY(!s.solve().ok());
    QVERIFY(!s.save().ok());
    QVERIFY(!s.choose_mice({}).ok());
    QVERIFY(!s.choose_mice({0, 0}).ok());
    QVERIFY(!s.choose_mice({7}).ok());
    QCOMPARE(s.step(), CalibrationStep::choose_mice);
  }

  void choose_mice_goes_to_forward() {
    CalibrationSteps s(devices_of(robot()), std::nullopt, file());
    QVERIFY(s.choose_mice(all_mice()).ok());
    QCOMPARE(s.step(), CalibrationStep::forward);
  }

  // Live distance from raw counts seeded by udev's MOUSE_DPI (the simulated
  // devices report their nominal dpi, the mean of the two axes rounded):
  // within 3 % of the 0.55 m push (the axes differ by up to 1.7 %).
  void forward_live_distance_and_straightness() {
    const SimulatedRobot r = robot();
    CalibrationSteps s(devices_of(r), std::nullopt, file());
    QVERIFY(s.choose_mice(all_mice()).ok());
    QVERIFY(!s.next().ok());  // nothing recorded yet
    QVERIFY(s.start().ok());
    QVERIFY(!s.start().ok());  // already recording
    feed(s, r, Scenario::forward);
    const LiveManeuver l = s.live();
    QVERIFY(l.recording);
    QVERIFY(l.frames > 100);
    QVERIFY2(std::abs(l.distance_m / 0.55 - 1.0) < 0.03, qPrintable(QString::number(l.distance_m)));
    // A straight push: every mouse's counts point one way (count noise of
    // 0.5 mm/√m and quantisation make it 0.99x, not 1).
    QVERIFY2(l.straightness > 0.99, qPrintable(QString::number(l.straightness)));
    QVERIFY(std::isnan(l.angle_rad));  // no previous calibration: no angle
    QVERIFY(s.stop(0.55).ok());
    QVERIFY(s.has_recording());
    QVERIFY(!s.live().recording);
  }

  void redo_discards_the_recording() {
    const SimulatedRobot r = robot();
    CalibrationSteps s(devices_of(r), std::nullopt, file());
    QVERIFY(s.choose_mice(all_mice()).ok());
    QVERIFY(s.start().ok());
    feed(s, r, Scenario::forward);
    QVERIFY(s.stop(0.55).ok());
    QVERIFY(s.redo().ok());
    QVERIFY(!s.has_recording());
    QCOMPARE(s.step(), CalibrationStep::forward);
    QVERIFY(!s.next().ok());
  }

  // The tape is read after the push: a value typed after stop() replaces the
  // one stop() got, only for a finished maneuver of the current step.
  void set_measured_corrects_the_current_maneuver() {
    const SimulatedRobot r = robot();
    CalibrationSteps s(devices_of(r), std::nullopt, file());
    QVERIFY(s.choose_mice(all_mice()).ok());
    QVERIFY(!s.set_measured(0.55).ok());  // nothing recorded yet
    QVERIFY(s.start().ok());
    feed(s, r, Scenario::forward);
    QVERIFY(!s.set_measured(0.55).ok());  // still recording
    QVERIFY(s.stop(0.50).ok());
    QCOMPARE(s.maneuver(CalibrationStep::forward)->distance_m, 0.50);
    QVERIFY(s.set_measured(0.55).ok());
    QCOMPARE(s.maneuver(CalibrationStep::forward)->distance_m, 0.55);
    QCOMPARE(s.maneuver(CalibrationStep::forward)->turns, 0.0);
    QVERIFY(s.next().ok());
    QCOMPARE(s.step(), CalibrationStep::spin);
    QVERIFY(!s.set_measured(1.0).ok());  // the spin holds nothing yet
    QCOMPARE(s.maneuver(CalibrationStep::forward)->distance_m, 0.55);  // untouched
    QVERIFY(s.start().ok());
    feed(s, r, Scenario::spin);
    QVERIFY(s.stop(2.0).ok());
    QVERIFY(s.set_measured(1.0).ok());  // spins take turns, not metres
    QCOMPARE(s.maneuver(CalibrationStep::spin)->turns, 1.0);
    QCOMPARE(s.maneuver(CalibrationStep::spin)->distance_m, 0.0);
  }

  // A spin seen with a previous calibration (the truth): live angle 2π ± 1 %.
  void spin_live_angle_with_previous() {
    const SimulatedRobot r = robot();
    CalibrationSteps s(devices_of(r), calibration_of(r), file());
    QVERIFY(s.choose_mice(all_mice()).ok());
    QVERIFY(s.start().ok());
    feed(s, r, Scenario::forward);
    QVERIFY(s.stop(0.55).ok());
    QVERIFY(s.next().ok());
    QCOMPARE(s.step(), CalibrationStep::spin);
    QVERIFY(!s.skip().ok());  // the spin is not optional
    QVERIFY(s.start().ok());
    feed(s, r, Scenario::spin);
    const double angle = s.live().angle_rad;
    QVERIFY2(std::abs(angle - 2 * std::numbers::pi) < 0.01 * 2 * std::numbers::pi, qPrintable(QString::number(angle)));
  }

  // The whole procedure: optional steps skipped or recorded, solve, review
  // against the previous file, save; and back_to() an earlier step.
  void full_procedure_save_and_review() {
    const SimulatedRobot r = robot();
    Calibration previous = calibration_of(r);
    previous.mice[0].theta_rad += 0.01;
    CalibrationSteps s(devices_of(r), previous, file());
    QVERIFY(s.choose_mice(all_mice()).ok());
    for (auto [scenario, value] : {std::pair{Scenario::forward, 0.55}, {Scenario::spin, 1.0}, {Scenario::lateral, 0.55}}) {
      QVERIFY(s.start().ok());
      feed(s, r, scenario);
      QVERIFY(s.stop(value).ok());
      QVERIFY(s.next().ok());
    }
    QCOMPARE(s.step(), CalibrationStep::drive);
    QVERIFY(s.skip().ok());
    QCOMPARE(s.step(), CalibrationStep::solve);
    QVERIFY(s.solve().ok());
    QCOMPARE(s.step(), CalibrationStep::review);
    QVERIFY(!s.result()->axes_tied);
    const auto diff = s.differences();
    QCOMPARE(diff.size(), std::size_t{4});
    // Previous θ of mouse 1 was 0.01 rad off the truth; the new one is
    // within 0.002 rad (≈ 4σ) of the truth, so the difference is −0.01 ± 0.002.
    QVERIFY2(std::abs(diff[0].theta_rad + 0.01) < 0.002, qPrintable(QString::number(diff[0].theta_rad)));
    QVERIFY(s.back_to(CalibrationStep::lateral).ok());
    QCOMPARE(s.step(), CalibrationStep::lateral);
    QVERIFY(!s.result().has_value());
    QVERIFY(s.has_recording());  // kept: it can be accepted again or redone
    QVERIFY(s.next().ok());
    QVERIFY(s.skip().ok());
    QVERIFY(s.solve().ok());
    QVERIFY(s.save("venue").ok());
    QCOMPARE(s.step(), CalibrationStep::saved);
    auto saved = load_calibration(file());
    QVERIFY(saved.ok());
    QCOMPARE(QString::fromStdString(saved->surface), QStringLiteral("venue"));
    QVERIFY(!s.back_to(CalibrationStep::forward).ok());
  }

  // Each maneuver kind has its one step and back; other steps record none.
  void steps_and_maneuvers_map_both_ways() {
    for (ManeuverKind k : {ManeuverKind::forward, ManeuverKind::lateral, ManeuverKind::spin, ManeuverKind::drive})
      QVERIFY(maneuver_of(step_of(k)) == k);
    for (CalibrationStep st : {CalibrationStep::choose_mice, CalibrationStep::solve, CalibrationStep::review,
                               CalibrationStep::saved, CalibrationStep::cancelled})
      QVERIFY(!maneuver_of(st).has_value());
  }

  // What the solver says, through the machine, about a known bad input: a
  // code and the maneuver it concerns (what the wizard decides by), for a
  // solve that fails (solve_error()) and for warnings on a result. The
  // simulator performs 0.55 m pushes and 1 turn; `typed` is what the user
  // entered afterwards (set_measured), the previous calibration the truth.
  void solve_outcomes_data() {
    QTest::addColumn<double>("push_typed_m");
    QTest::addColumn<double>("turns_typed");
    QTest::addColumn<bool>("lateral");
    QTest::addColumn<bool>("solves");
    QTest::addColumn<CalibrationIssueCode>("code");
    QTest::addColumn<int>("maneuver");  // ManeuverKind
    using C = CalibrationIssueCode;
    QTest::newRow("zero push distance") << 0.0 << 1.0 << true << false << C::bad_distance << int(ManeuverKind::forward);
    QTest::newRow("zero turns") << 0.55 << 0.0 << true << false << C::bad_turns << int(ManeuverKind::spin);
    QTest::newRow("push typed in cm") << 55.0 << 1.0 << false << true << C::dpi_mismatch << int(ManeuverKind::forward);
    QTest::newRow("2 turns typed for 1") << 0.55 << 2.0 << true << true << C::spin_turns_mismatch
                                         << int(ManeuverKind::spin);
    QTest::newRow("no lateral push") << 0.55 << 1.0 << false << true << C::axes_tied << int(ManeuverKind::lateral);
  }
  void solve_outcomes() {
    QFETCH(double, push_typed_m);
    QFETCH(double, turns_typed);
    QFETCH(bool, lateral);
    QFETCH(bool, solves);
    QFETCH(CalibrationIssueCode, code);
    QFETCH(int, maneuver);
    const SimulatedRobot r = robot();
    CalibrationSteps s(devices_of(r), calibration_of(r), file());
    QVERIFY(s.choose_mice(all_mice()).ok());
    for (auto [scenario, typed] : {std::pair{Scenario::forward, push_typed_m}, {Scenario::spin, turns_typed},
                                   {Scenario::lateral, 0.55}}) {
      if (scenario == Scenario::lateral && !lateral) {
        QVERIFY(s.skip().ok());
        continue;
      }
      QVERIFY(s.start().ok());
      feed(s, r, scenario);
      QVERIFY(s.stop(scenario == Scenario::spin ? 1.0 : 0.55).ok());
      QVERIFY(s.set_measured(typed).ok());
      QVERIFY(s.next().ok());
    }
    QVERIFY(s.skip().ok());  // no free drive
    const Status st = s.solve();
    QCOMPARE(st.ok(), solves);
    const auto want = static_cast<ManeuverKind>(maneuver);
    if (!solves) {
      QVERIFY(s.solve_error().has_value());
      QCOMPARE(s.solve_error()->code, code);
      QVERIFY(s.solve_error()->maneuver == want);
      QCOMPARE(st.error().message, s.solve_error()->message);
      QCOMPARE(s.step(), CalibrationStep::solve);
      return;
    }
    QVERIFY(!s.solve_error().has_value());
    QString all;
    for (const CalibrationIssue& w : s.result()->warnings)
      all += QString::fromLatin1(to_string(w.code)) + QStringLiteral(": ") + QString::fromStdString(w.message) + QLatin1Char('\n');
    QVERIFY2(std::any_of(s.result()->warnings.begin(), s.result()->warnings.end(),
                         [&](const CalibrationIssue& w) { return w.code == code && w.maneuver == want; }),
             qPrintable(all));
  }

  // A refused solve, then the typed value corrected: the next solve works
  // and solve_error() is gone.
  void solve_error_clears_after_a_good_solve() {
    const SimulatedRobot r = robot();
    CalibrationSteps s(devices_of(r), std::nullopt, file());
    QVERIFY(s.choose_mice(all_mice()).ok());
    QVERIFY(push_and_spin_to_solve(s, r, 0.0));
    QVERIFY(!s.solve().ok());
    QVERIFY(s.solve_error() && s.solve_error()->code == CalibrationIssueCode::bad_distance);
    QVERIFY(s.back_to(CalibrationStep::forward).ok());
    QVERIFY(s.set_measured(0.55).ok());
    QVERIFY(s.next().ok());  // the forward push, corrected
    QVERIFY(s.next().ok());  // the spin, kept
    QVERIFY(s.skip().ok());
    QVERIFY(s.skip().ok());
    QCOMPARE(s.step(), CalibrationStep::solve);
    QVERIFY(s.solve().ok());
    QVERIFY(!s.solve_error().has_value());
  }

  // Cancelling, even in review, leaves the previous file byte-for-byte.
  void cancel_keeps_previous_file() {
    const SimulatedRobot r = robot();
    const std::string path = dir_.filePath(QStringLiteral("keep.json")).toStdString();
    QVERIFY(save_calibration(calibration_of(r), path).ok());
    QFile f(QString::fromStdString(path));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();
    CalibrationSteps s(devices_of(r), calibration_of(r), path);
    QVERIFY(s.choose_mice(all_mice()).ok());
    QVERIFY(push_and_spin_to_solve(s, r, 0.55));
    QVERIFY(s.solve(CalibrationMethod::paper).ok());
    s.cancel();
    QCOMPARE(s.step(), CalibrationStep::cancelled);
    QVERIFY(!s.save().ok());
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
  }
};

QTEST_GUILESS_MAIN(TestCalibrationSteps)
#include "tst_calibration_steps.moc"
