// SPDX-License-Identifier: GPL-3.0-or-later
// The Simulator menu end to end (offscreen): choosing a drive or switching a
// simulated fault on reopens the simulator with it, and it reaches the
// frames — the estimator sees the lifted mouse go quiet in exactly the
// intervals simulated_faults() gives for that robot.
#include <QAction>
#include <QApplication>
#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "main_window.hpp"
#include "model/simulator_faults.hpp"
#include "model/source_opening.hpp"
#include "odomice/simulator.hpp"
#include "tracking_session.hpp"

using namespace odomice;
using namespace odomice::ui;

namespace {

QAction* action(MainWindow& window, const char* name) {
  QAction* a = window.findChild<QAction*>(QString::fromLatin1(name));
  if (!a) qFatal("no action %s", name);
  return a;
}

// A 30 s simulator run, as fast as the estimator goes.
SourceSpec short_simulation() {
  SourceSpec spec;
  spec.kind = SourceKind::simulator;
  spec.simulation.duration_s = 30.0;
  return spec;
}

// Steps of `mouse` that are not ok and whose time falls inside one of its
// lifted `intervals` — read from the history's CSV (t_s, health_N), what
// File → Export path CSV writes.
std::size_t not_ok_inside(const TrackHistory& h, std::size_t mouse, const std::vector<FaultInterval>& intervals) {
  std::FILE* f = std::tmpfile();
  if (!f || !h.write_csv(f)) qFatal("cannot write the history's CSV");
  std::rewind(f);
  QFile file;
  if (!file.open(f, QIODevice::ReadOnly)) qFatal("cannot read the history's CSV");
  const QStringList lines = QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  file.close();
  std::fclose(f);
  const int column = lines.value(0).split(QLatin1Char(',')).indexOf(QStringLiteral("health_%1").arg(mouse));
  if (column < 0) qFatal("no health column for mouse %zu", mouse);
  std::size_t n = 0;
  for (int i = 1; i < lines.size(); ++i) {
    const QStringList cells = lines[i].split(QLatin1Char(','));
    if (cells.value(column) == QStringLiteral("ok")) continue;
    const auto t_us = std::llround(cells.value(0).toDouble() * 1e6);
    n += std::any_of(intervals.begin(), intervals.end(), [&](const FaultInterval& fi) {
      return fi.mouse == mouse && fi.kind == SimulatedFault::lifted && t_us >= fi.begin_us && t_us < fi.end_us;
    });
  }
  return n;
}

}  // namespace

class TestSimulatorMenu : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QCoreApplication::setOrganizationName(QStringLiteral("odomice-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_simulator_menu"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("settings")));
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("settings")));
  }

  void lifting_off_reaches_the_estimator() {
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    session.setSpeed(0.0);
    QSignalSpy finished(&session, &TrackingSession::finished);
    QVERIFY(window.openSource(short_simulation()));
    QVERIFY(finished.wait(60000));
    QAction* lifting = action(window, "action_fault_lifting_off");
    QVERIFY(!lifting->isChecked());
    QCOMPARE(lifting->text(), QStringLiteral("Mouse 2 &lifting off"));  // the default robot's 2nd mouse
    const std::size_t mouse = faulty_mouse(GuiFault::lifting_off, 4);
    QCOMPARE(mouse, std::size_t{1});

    // The lifted intervals this robot will have, from the healthy run's spec
    // with the fault on: the menu must reach exactly that simulator.
    SourceSpec faulty = session.spec();
    faulty.simulator_faults.lifting_off = true;
    auto robot = simulated_robot(faulty);
    QVERIFY(robot.ok());
    const auto faults = simulated_faults(*robot, faulty.simulation);
    double lifted_s = 0;
    for (const FaultInterval& f : faults) {
      QCOMPARE(f.mouse, mouse);
      lifted_s += static_cast<double>(f.end_us - f.begin_us) * 1e-6;
    }
    QVERIFY2(faults.size() >= 5, "0.5 lift-offs per second over ~29 s of driving");
    const std::size_t healthy_flags = not_ok_inside(session.history(), mouse, faults);

    finished.clear();
    lifting->trigger();
    QVERIFY(lifting->isChecked());
    QVERIFY(session.spec().simulator_faults.lifting_off);
    QCOMPARE(session.spec().kind, SourceKind::simulator);
    QVERIFY(finished.wait(60000));
    const std::size_t flags = not_ok_inside(session.history(), mouse, faults);
    qInfo("%zu lift-offs (%.1f s): mouse 2 not ok in %zu steps inside them (healthy run: %zu)", faults.size(), lifted_s,
          flags, healthy_flags);
    // The estimator leaves a silent mouse out within its lift-off; the
    // healthy run has nothing there to flag.
    QVERIFY2(flags > healthy_flags, qPrintable(QStringLiteral("%1 vs %2").arg(flags).arg(healthy_flags)));

    // Off again: the healthy robot.
    finished.clear();
    lifting->trigger();
    QVERIFY(!lifting->isChecked() && !session.spec().simulator_faults.any());
    QVERIFY(finished.wait(60000));
    QCOMPARE(not_ok_inside(session.history(), mouse, faults), healthy_flags);
  }

  void drives_and_faults_follow_the_spec() {
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    session.setSpeed(0.0);
    QVERIFY(window.openSource(short_simulation()));
    QVERIFY(action(window, "action_drive_arcs")->isChecked());
    QVERIFY(!action(window, "action_drive_fast")->isChecked());

    // The fast drive: the session's truth is a match robot's.
    action(window, "action_drive_fast")->trigger();
    QCOMPARE(session.spec().simulation.scenario, Scenario::fast);
    QVERIFY(action(window, "action_drive_fast")->isChecked() && !action(window, "action_drive_arcs")->isChecked());
    double peak_m_s = 0;
    const auto& truth = session.truth();
    for (std::size_t i = 1; i < truth.size(); ++i)
      peak_m_s = std::max(peak_m_s, std::hypot(truth[i].pose.x_m - truth[i - 1].pose.x_m,
                                               truth[i].pose.y_m - truth[i - 1].pose.y_m) /
                                        (truth[i].t_s - truth[i - 1].t_s));
    QVERIFY2(peak_m_s >= 1.5, qPrintable(QString::number(peak_m_s)));

    // Too slow on the fast drive: mouse 3's sensor and calibration say 0.7 m/s.
    action(window, "action_fault_too_slow")->trigger();
    QCOMPARE(session.spec().simulation.scenario, Scenario::fast);  // the drive stays
    auto robot = simulated_robot(session.spec());
    QVERIFY(robot.ok());
    QCOMPARE(robot->mice[2].max_speed_mps, 0.7);
    QCOMPARE(robot->mice[2].truth.max_speed_mps, 0.7);
    QVERIFY(!simulated_faults(*robot, session.spec().simulation).empty());

    // The wrong height too: both on, on two mice.
    action(window, "action_fault_wrong_height")->trigger();
    robot = simulated_robot(session.spec());
    QVERIFY(robot.ok());
    QCOMPARE(robot->mice[3].noise_gain, 10.0);
    QCOMPARE(robot->mice[2].max_speed_mps, 0.7);
    QVERIFY(action(window, "action_fault_too_slow")->isChecked() && action(window, "action_fault_wrong_height")->isChecked());

    // The bumpy drive keeps the faults.
    action(window, "action_drive_bumpy")->trigger();
    QCOMPARE(session.spec().simulation.scenario, Scenario::bumpy);
    QVERIFY(session.spec().simulator_faults.too_slow && session.spec().simulator_faults.wrong_height);
  }

 private:
  QTemporaryDir dir_;
};

QTEST_MAIN(TestSimulatorMenu)
#include "tst_simulator_menu.moc"
