// The desktop application end to end (offscreen): the session's acquisition
// thread, the views it feeds, and the window's source switching.
//
// Truth for each check: the simulator (known mice, known path), and the
// CLI's own way of tracking a recording (cmd_track.cpp's loop, repeated here)
// — the GUI must reach the very same pose, not merely a close one.
#include <QApplication>
#include <QDir>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <cmath>

#include <qcustomplot.h>

#include "acquisition_worker.hpp"
#include "gui_test_support.hpp"
#include "main_window.hpp"
#include "mice_table_model.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/estimator.hpp"
#include "odomice/recording.hpp"
#include "odomice/simulator.hpp"
#include "path_view.hpp"
#include "replay_bar.hpp"
#include "residual_plot.hpp"
#include "source_picker.hpp"
#include "startup.hpp"
#include "tracking_session.hpp"
#include "twist_plot.hpp"

using namespace odomice;
using namespace odomice::ui;

namespace {

// Same estimator as the CLI: identical frames in identical order give
// identical floating-point results, so the bound is far below anything
// physical; 1e-9 m leaves room only for nothing (the result must be equal).
constexpr double kSamePoseM = 1e-9;

int tasks_in_process() { return int(QDir(QStringLiteral("/proc/self/task")).entryList(QDir::Dirs | QDir::NoDotAndDotDot).size()); }

}  // namespace

using namespace odomice::gui_test;

class TestTrackingSession : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QStandardPaths::setTestModeEnabled(true);  // QSettings away from the user's
    calibration_ = dir_.filePath(QStringLiteral("cal.json")).toStdString();
    QVERIFY(save_calibration(calibration_of(default_simulated_robot()), calibration_).ok());
  }

  void starts_on_simulator_and_path_grows() {
    // No mice plugged in (as on CI): startup runs the simulator.
    const SourceSpec spec = startup_spec(StartupArgs{}, /*mice_present=*/false);
    QCOMPARE(spec.kind, SourceKind::simulator);
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    QVERIFY(window.openSource(spec));
    QVERIFY(window.windowTitle().contains(QStringLiteral("simulator")));
    QVERIFY(window.windowTitle().contains(QStringLiteral("calibration")));
    QCOMPARE(window.sourcePicker()->currentKind(), SourceKind::simulator);

    // Real-time replay at 1×: after ~1 s of wall time the path has points
    // (10 ms steps: ~100 per second; > 20 allows for a slow CI machine).
    QTRY_VERIFY_WITH_TIMEOUT(session.history().size() > 20, 10000);
    const auto early = session.history().path().appended();
    QTRY_VERIFY_WITH_TIMEOUT(session.history().path().appended() > early + 20, 10000);
    QVERIFY(session.history().t_s().back() > session.startTimeS());

    // Pause by clicking the replay bar's button: stream time stops.
    QTest::mouseClick(window.replayBar()->playButton(), Qt::LeftButton);
    QVERIFY(session.isPaused());
    QTest::qWait(150);  // let the worker's last paced round land
    session.drain();
    const double paused_at = session.streamTimeS();
    QTest::qWait(400);
    session.drain();
    QCOMPARE(session.streamTimeS(), paused_at);
    QTest::mouseClick(window.replayBar()->playButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(session.streamTimeS() > paused_at, 5000);

    // Every plot has labelled axes with units.
    QCOMPARE(window.pathView()->xAxis->label(), QStringLiteral("x (m)"));
    QCOMPARE(window.pathView()->yAxis->label(), QStringLiteral("y (m)"));
    QCOMPARE(window.residualPlot()->yAxis->label(), QStringLiteral("residual (mm)"));
    QCOMPARE(window.twistPlot()->yAxis->label(), QStringLiteral("speed (m/s)"));
    QCOMPARE(window.twistPlot()->yAxis2->label(), QStringLiteral("turn rate (rad/s)"));
    QCOMPARE(window.twistPlot()->xAxis->label(), QStringLiteral("time (s)"));
    // Equal axis scaling: a metre is as long in x as in y (within a pixel).
    auto* path = window.pathView();
    const double x_px_per_m = path->axisRect()->width() / path->xAxis->range().size();
    const double y_px_per_m = path->axisRect()->height() / path->yAxis->range().size();
    QVERIFY2(std::abs(x_px_per_m - y_px_per_m) < 1.0, qPrintable(QStringLiteral("%1 vs %2").arg(x_px_per_m).arg(y_px_per_m)));
  }

  void replay_ends_at_cli_pose() {
    const std::string rec = dir_.filePath(QStringLiteral("square.yaml")).toStdString();
    QVERIFY(write_simulated_recording(rec, Scenario::square, 5));
    const Pose2 cli = track_like_cli(rec, calibration_);
    QVERIFY(std::isfinite(cli.x_m));

    TrackingSession session;
    session.setSpeed(0.0);  // as fast as possible
    SourceSpec spec;
    spec.kind = SourceKind::recording;
    spec.recording_path = rec;
    spec.calibration_path = calibration_;
    QSignalSpy finished(&session, &TrackingSession::finished);
    QVERIFY(session.open(spec).ok());
    QVERIFY(finished.wait(60000));
    const Pose2 gui = session.history().pose();
    QVERIFY2(std::abs(gui.x_m - cli.x_m) < kSamePoseM && std::abs(gui.y_m - cli.y_m) < kSamePoseM &&
                 std::abs(gui.phi_rad - cli.phi_rad) < kSamePoseM,
             qPrintable(pose_text(gui) + QStringLiteral(" vs CLI ") + pose_text(cli)));
    // The square's side is 0.5 m: the path went somewhere (not a trivial 0 = 0).
    QVERIFY(session.history().path().appended() > 100);
  }

  void seek_fast_forwards_to_the_same_pose() {
    // Seeking re-runs up to the target: pausing there and resuming to the end
    // must still end exactly where an uninterrupted run ends.
    const std::string rec = dir_.filePath(QStringLiteral("square.yaml")).toStdString();
    const Pose2 cli = track_like_cli(rec, calibration_);
    TrackingSession session;
    SourceSpec spec;
    spec.kind = SourceKind::recording;
    spec.recording_path = rec;
    spec.calibration_path = calibration_;
    session.setPaused(true);
    QVERIFY(session.open(spec).ok());
    session.seek(5.0);
    QTRY_VERIFY_WITH_TIMEOUT(session.streamTimeS() >= 4.99, 20000);
    QVERIFY(session.streamTimeS() < 5.2);  // stopped at the target, paused
    QSignalSpy finished(&session, &TrackingSession::finished);
    session.setSpeed(0.0);
    session.setPaused(false);
    QVERIFY(finished.wait(60000));
    const Pose2 gui = session.history().pose();
    QVERIFY2(std::abs(gui.x_m - cli.x_m) < kSamePoseM && std::abs(gui.y_m - cli.y_m) < kSamePoseM,
             qPrintable(pose_text(gui) + QStringLiteral(" vs CLI ") + pose_text(cli)));
  }

  void faulty_mouse_turns_outlier() {
    // resources/mice/four-one-faulty.json: mouse index 2 counts 1.2× too
    // much. Its status light must show "outlier"; the healthy mice must not
    // be the ones flagged (a few marks each are allowed at motion changes).
    TrackingSession session;
    MainWindow window(&session);
    SourceSpec spec;
    spec.simulator_mice_path = ODOMICE_RESOURCES_DIR "/mice/four-one-faulty.json";
    spec.simulation.duration_s = 0.0;  // the default ~2.5 m of arcs
    session.setSpeed(0.0);
    int outlier_lights[4] = {0, 0, 0, 0};
    connect(&session, &TrackingSession::updated, this, [&] {
      for (int row = 0; row < window.miceModel()->rowCount() && row < 4; ++row) {
        const auto health = MouseHealth(window.miceModel()->index(row, MiceTableModel::Status)
                                            .data(MiceTableModel::HealthRole).toInt());
        if (health == MouseHealth::outlier) ++outlier_lights[row];
      }
    });
    QSignalSpy finished(&session, &TrackingSession::finished);
    QVERIFY(window.openSource(spec));
    QVERIFY(finished.wait(60000));
    QCOMPARE(window.miceModel()->rowCount(), 4);
    QVERIFY2(outlier_lights[2] > 0, "the faulty mouse's light never showed outlier");
    QCOMPARE(window.miceModel()->index(2, MiceTableModel::Status).data(Qt::DisplayRole).toString(),
             session.history().health(2) == MouseHealth::outlier ? QStringLiteral("outlier")
                                                                 : MiceTableModel::health_label(session.history().health(2)));
    std::size_t marks[4] = {0, 0, 0, 0};
    for (const auto& m : session.history().outliers()) ++marks[m.mouse];
    QVERIFY2(marks[2] > marks[0] + marks[1] + marks[3],
             qPrintable(QStringLiteral("outlier marks %1 %2 %3 %4").arg(marks[0]).arg(marks[1]).arg(marks[2]).arg(marks[3])));
  }

  void record_then_replay_round_trip() {
    // Record the simulator from its first frame (paused until recording),
    // replay the file: the same frames give exactly the same final pose.
    const QString rec = dir_.filePath(QStringLiteral("recorded.yaml"));
    Pose2 recorded_pose;
    {
      TrackingSession session;
      SourceSpec spec;
      spec.simulation.duration_s = 0.0;
      spec.simulation.scenario = Scenario::arcs;
      session.setPaused(true);
      session.setSpeed(0.0);
      QVERIFY(session.open(spec).ok());
      QSignalSpy recording(&session, &TrackingSession::recordingChanged);
      QVERIFY(session.startRecording(rec).ok());
      QCOMPARE(recording.count(), 1);
      QVERIFY(session.isRecording());
      QSignalSpy finished(&session, &TrackingSession::finished);
      session.setPaused(false);
      QVERIFY(finished.wait(60000));
      QVERIFY(session.stopRecording().ok());
      QVERIFY(!session.isRecording());
      recorded_pose = session.history().pose();
    }
    QVERIFY(std::hypot(recorded_pose.x_m, recorded_pose.y_m) > 0.1);  // it drove
    TrackingSession replay;
    SourceSpec spec;
    spec.kind = SourceKind::recording;
    spec.recording_path = rec.toStdString();
    spec.calibration_path = calibration_;
    replay.setSpeed(0.0);
    QSignalSpy finished(&replay, &TrackingSession::finished);
    QVERIFY(replay.open(spec).ok());
    QVERIFY(finished.wait(60000));
    const Pose2 p = replay.history().pose();
    QVERIFY2(std::abs(p.x_m - recorded_pose.x_m) < kSamePoseM && std::abs(p.y_m - recorded_pose.y_m) < kSamePoseM,
             qPrintable(pose_text(p) + QStringLiteral(" vs recorded ") + pose_text(recorded_pose)));
  }

  void source_picker_switches_without_leaking_threads() {
    const std::string rec = dir_.filePath(QStringLiteral("square.yaml")).toStdString();
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    QVERIFY(window.openSource(SourceSpec{}));
    QTRY_VERIFY(session.history().size() > 0);
    const int tasks_before = tasks_in_process();
    QCOMPARE(AcquisitionWorker::threads_alive(), 1);

    for (int round = 0; round < 5; ++round) {
      SourceSpec recording;
      recording.kind = SourceKind::recording;
      recording.recording_path = rec;
      recording.calibration_path = calibration_;
      QVERIFY(window.openSource(recording));
      QCOMPARE(window.sourcePicker()->currentKind(), SourceKind::recording);
      QCOMPARE(AcquisitionWorker::threads_alive(), 1);
      QTRY_VERIFY(session.history().size() > 0);
      // Back to the simulator through the picker itself (Up from "Recording…").
      window.sourcePicker()->setFocus();
      QTest::keyClick(window.sourcePicker(), Qt::Key_Up);
      QCOMPARE(session.spec().kind, SourceKind::simulator);
      QVERIFY(window.windowTitle().contains(QStringLiteral("simulator")));
      QCOMPARE(AcquisitionWorker::threads_alive(), 1);
    }
    // Live mice with none plugged in: the error is in the window, and the
    // previous run's thread is gone, not leaked.
    QTest::keyClick(window.sourcePicker(), Qt::Key_End);
    QVERIFY(AcquisitionWorker::threads_alive() <= 1);
    if (!session.isOpen()) {
      QVERIFY(!window.statusBar()->currentMessage().isEmpty());
      QCOMPARE(AcquisitionWorker::threads_alive(), 0);
    }
    session.close();
    QCOMPARE(AcquisitionWorker::threads_alive(), 0);
    QVERIFY2(tasks_in_process() <= tasks_before - 1 + 1,
             qPrintable(QStringLiteral("threads: %1 before, %2 after").arg(tasks_before).arg(tasks_in_process())));
  }

 private:
  QTemporaryDir dir_;
  std::string calibration_;
};

QTEST_MAIN(TestTrackingSession)
#include "tst_tracking_session.moc"
