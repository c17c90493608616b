// The minimal GUI: on the simulator the estimated path grows and follows the
// truth; the window shows it with labelled axes.
#include <QApplication>
#include <QSignalSpy>
#include <QTest>

#include <cmath>

#include <qcustomplot.h>

#include "main_window.hpp"
#include "odomice/simulator.hpp"
#include "tracking_session.hpp"

using namespace odomice;

class TestTrackingSession : public QObject {
  Q_OBJECT
 private slots:
  void path_grows_and_follows_truth() {
    SimulatedRobot robot = default_simulated_robot();
    SimulationOptions options;
    options.scenario = Scenario::arcs;
    options.seed = 3;
    auto source = make_simulator(robot, options);
    std::vector<MouseModel> mice;
    for (const auto& m : robot.mice) mice.push_back(m.truth);
    Calibration cal;
    cal.mice = mice;
    auto map = match_devices(cal, source->devices());
    QVERIFY(map.ok());
    ui::TrackingSession session(std::move(source), mice, *map);
    ui::MainWindow window(&session);
    window.show();
    QVERIFY(window.windowTitle().contains(QStringLiteral("simulat")));

    // Drive stream time forward by hand (deterministic, no wall clock).
    session.advance_to(2'000'000);
    const auto early = session.estimated_x().size();
    QVERIFY(early > 10);
    QSignalSpy finished(&session, &ui::TrackingSession::finished);
    session.advance_to(std::int64_t(1) << 60);
    QCOMPARE(finished.count(), 1);
    QVERIFY(session.estimated_x().size() > early);

    // Default robot has per-mouse noise; the end should still be within 2 cm
    // of the truth after ~2.5 m (1 % of the distance, far above the expected
    // few mm, so this checks wiring, not accuracy).
    const Pose2 end = session.pose();
    const Pose2 truth = session.truth().back().pose;
    QVERIFY2(std::hypot(end.x_m - truth.x_m, end.y_m - truth.y_m) < 0.02,
             qPrintable(QStringLiteral("%1 %2 vs %3 %4").arg(end.x_m).arg(end.y_m).arg(truth.x_m).arg(truth.y_m)));

    auto* plot = window.findChild<QCustomPlot*>();
    QVERIFY(plot);
    QCOMPARE(plot->xAxis->label(), QStringLiteral("x (m)"));
    QCOMPARE(plot->yAxis->label(), QStringLiteral("y (m)"));
  }
};

QTEST_MAIN(TestTrackingSession)
#include "tst_tracking_session.moc"
