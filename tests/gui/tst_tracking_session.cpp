// SPDX-License-Identifier: GPL-3.0-or-later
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

#include "gui_test_support.hpp"
#include "main_window.hpp"
#include "model/acquisition_worker.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/estimator.hpp"
#include "odomice/recording.hpp"
#include "odomice/simulator.hpp"
#include "startup.hpp"
#include "tracking_session.hpp"
#include "views/cached_curve.hpp"
#include "views/mice_table_model.hpp"
#include "views/path_view.hpp"
#include "views/replay_bar.hpp"
#include "views/residual_plot.hpp"
#include "views/source_combo.hpp"
#include "views/twist_plot.hpp"

using namespace odomice;
using namespace odomice::ui;

namespace {

// Same estimator as the CLI: identical frames in identical order give
// identical floating-point results, so the bound is far below anything
// physical; 1e-9 m leaves room only for nothing (the result must be equal).
constexpr double kSamePoseM = 1e-9;

// A plain run of what the session opens for `spec`: every step's time and pose.
std::vector<TimedPose> plain_run(const SourceSpec& spec) {
  auto opened = open_source(spec);
  if (!opened) return {};
  Estimator estimator(opened->mice, opened->device_to_mouse, spec.estimator);
  std::vector<TimedPose> steps;
  const StepCallback on_step = [&steps](const Step& s) { steps.push_back({s.t_s, s.pose}); };
  if (!for_each_frame(*opened->source, [&](const Frame& f) { estimator.push(f, on_step); })) return {};
  estimator.finish(on_step);
  return steps;
}

// The history's first n steps are the plain run's, bit for bit.
QString first_steps_differ(const TrackHistory& h, const std::vector<TimedPose>& ref, std::size_t n) {
  if (h.size() < n || ref.size() < n) return QStringLiteral("only %1 / %2 steps").arg(h.size()).arg(ref.size());
  for (std::size_t s = 0; s < n; ++s) {
    if (h.t_s()[s] != ref[s].t_s) return QStringLiteral("step %1: t %2 vs %3").arg(s).arg(h.t_s()[s]).arg(ref[s].t_s);
  }
  return {};
}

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
    QCOMPARE(window.sourceCombo()->currentKind(), SourceKind::simulator);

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

  void seek_back_resumes_from_a_checkpoint_exactly() {
    // 40 s of the simulator: checkpoints every 10 s. Seek back (paused) to
    // 25 s and to 3 s, then play to the end: every step of the history and
    // the final pose must equal a plain run's exactly (same frames in the
    // same order into a copy of the same estimator state: bit-identical).
    SourceSpec spec;
    spec.simulation.duration_s = 40.0;
    const std::vector<TimedPose> ref = plain_run(spec);
    QVERIFY(ref.size() > 3000);  // 10 ms steps over 40 s
    TrackingSession session;
    session.setSpeed(0.0);
    QSignalSpy finished(&session, &TrackingSession::finished);
    QVERIFY(session.open(spec).ok());
    QVERIFY(finished.wait(60000));
    QCOMPARE(session.history().size(), ref.size());
    QVERIFY2(session.checkpointCount() >= 4, qPrintable(QString::number(session.checkpointCount())));

    session.setPaused(true);
    for (const double target : {25.0, 3.0}) {
      session.seek(target);
      // Stopped at the target: streamTimeS() is the last frame read (<= target).
      QTRY_VERIFY_WITH_TIMEOUT(session.streamTimeS() >= target - 0.02 && session.streamTimeS() <= target, 20000);
      QTRY_VERIFY_WITH_TIMEOUT(!session.history().t_s().empty() && session.history().t_s().back() > target - 0.05, 20000);
      const std::size_t n = session.history().size();
      QVERIFY2(n < ref.size() && ref[n - 1].t_s <= target + 0.01, qPrintable(QString::number(n)));
      QVERIFY2(first_steps_differ(session.history(), ref, n).isEmpty(), qPrintable(first_steps_differ(session.history(), ref, n)));
      const Pose2 p = session.history().pose();
      QVERIFY2(p.x_m == ref[n - 1].pose.x_m && p.y_m == ref[n - 1].pose.y_m && p.phi_rad == ref[n - 1].pose.phi_rad,
               qPrintable(pose_text(p) + QStringLiteral(" vs plain ") + pose_text(ref[n - 1].pose)));
    }
    finished.clear();
    session.setPaused(false);
    QVERIFY(finished.wait(60000));
    QCOMPARE(session.history().size(), ref.size());
    QVERIFY2(first_steps_differ(session.history(), ref, ref.size()).isEmpty(),
             qPrintable(first_steps_differ(session.history(), ref, ref.size())));
    const Pose2 end = session.history().pose();
    QVERIFY2(end.x_m == ref.back().pose.x_m && end.y_m == ref.back().pose.y_m && end.phi_rad == ref.back().pose.phi_rad,
             qPrintable(pose_text(end) + QStringLiteral(" vs plain ") + pose_text(ref.back().pose)));
    QVERIFY(std::hypot(end.x_m, end.y_m) > 0.1);  // it drove: not a trivial 0 = 0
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

    // One mark per outlier step: as many as the estimator's outlier flags in
    // a plain run of the same simulation (exact count, per mouse).
    std::size_t flagged[4] = {0, 0, 0, 0};
    {
      auto opened = open_source(spec);
      QVERIFY(opened.ok());
      Estimator estimator(opened->mice, opened->device_to_mouse, spec.estimator);
      const StepCallback on_step = [&](const Step& s) {
        for (std::size_t i = 0; i < 4 && i < s.outlier.size(); ++i) flagged[i] += s.outlier[i];
      };
      QVERIFY(for_each_frame(*opened->source, [&](const Frame& f) { estimator.push(f, on_step); }).ok());
      estimator.finish(on_step);
    }
    for (int i = 0; i < 4; ++i) QCOMPARE(marks[i], flagged[i]);
    QVERIFY2(flagged[2] > 50, qPrintable(QString::number(flagged[2])));  // the fault shows in many steps

    // Drawn: thinned to one per 10 px cell and mouse, and every outlier step
    // lies within one cell diagonal of the drawn mark it maps to.
    auto* view = window.pathView();
    view->refresh();
    const auto& of = view->outlierMarkOf();
    QCOMPARE(of.size(), session.history().outliers().size());
    const double cell_m = PathView::kMarkCellPx * view->xAxis->range().size() / view->axisRect()->width();
    const auto drawn = view->drawnOutlierMarks();
    QVERIFY2(drawn > 0 && drawn <= of.size(), qPrintable(QString::number(drawn)));
    for (std::size_t i = 0; i < of.size(); ++i) {
      const auto& mark = session.history().outliers()[i];
      const auto it = view->outlierMarks()->data()->at(int(of[i]));
      QVERIFY2(std::hypot(it->key - mark.x_m, it->value - mark.y_m) <= cell_m * std::sqrt(2.0),
               qPrintable(QStringLiteral("mark %1 is %2 m from its drawn mark").arg(i).arg(std::hypot(it->key - mark.x_m, it->value - mark.y_m))));
    }
  }

  void cached_path_draws_what_a_plain_curve_draws() {
    // The path view draws long paths from a cached image, stroking only the
    // points added since the last replot. The widget's pixels must equal a
    // plain QCPCurve's drawing of the same data, and a tick that only adds
    // points must not render the image again.
    auto make = [](bool caching) {
      auto* plot = new QCustomPlot;
      plot->resize(640, 480);
      plot->xAxis->setRange(-1.2, 1.2);
      plot->yAxis->setRange(-1.2, 1.2);
      auto* curve = new CachedCurve(plot->xAxis, plot->yAxis);
      curve->setCaching(caching);
      curve->setPen(QPen(QColor(20, 70, 190), 1.0));
      curve->setAntialiased(false);
      plot->show();
      return std::pair{plot, curve};
    };
    auto [cached_plot, cached] = make(true);
    auto [plain_plot, plain] = make(false);
    PathDecimator path(0.25e-3, 10);
    // A level of <= 0.25 px (~1 mm): ~4000 points per tick, so the cache
    // is in use from the second tick on.
    const double m_per_px = 2.4 / 600, max_px = 0.25;
    std::uint64_t renders_after_first = 0;
    for (int tick = 0; tick < 8; ++tick) {
      for (int i = 0; i < 4000; ++i) {  // a rosette: the curve crosses itself
        const double a = (tick * 4000 + i) * 1e-3;
        // ±1 mm of zig-zag: noise the sleeve (0.25 mm here) cannot smooth
        // away, so thousands of points stay and the cache is in use.
        const double r = std::cos(2.7 * a) + (i % 2 ? 1e-3 : -1e-3);
        path.append(std::cos(a) * r, std::sin(a) * r);
      }
      cached->show(path, m_per_px, max_px);
      cached_plot->replot(QCustomPlot::rpImmediateRefresh);
      if (tick == 2) renders_after_first = cached->cacheRenders();
    }
    QVERIFY(cached->shownPoints() > std::size_t(CachedCurve::kCacheFromPoints));  // the cache was in use
    QVERIFY(renders_after_first >= 1);
    QCOMPARE(cached->cacheRenders(), renders_after_first);  // ticks 3..7 only appended
    plain->show(path, m_per_px, max_px);
    plain_plot->replot(QCustomPlot::rpImmediateRefresh);
    const QImage a = cached_plot->grab().toImage(), b = plain_plot->grab().toImage();
    QCOMPARE(a.size(), b.size());
    int differ = 0;
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x) differ += a.pixel(x, y) != b.pixel(x, y);
    QVERIFY2(differ == 0, qPrintable(QStringLiteral("%1 pixels differ").arg(differ)));
    // Zooming renders the image again, once.
    cached_plot->xAxis->setRange(-0.6, 0.6);
    cached_plot->replot(QCustomPlot::rpImmediateRefresh);
    QCOMPARE(cached->cacheRenders(), renders_after_first + 1);
    delete cached_plot;
    delete plain_plot;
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

  void source_combo_switches_without_leaking_threads() {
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
      QCOMPARE(window.sourceCombo()->currentKind(), SourceKind::recording);
      QCOMPARE(AcquisitionWorker::threads_alive(), 1);
      QTRY_VERIFY(session.history().size() > 0);
      // Back to the simulator through the combo itself (Up from "Recording…").
      window.sourceCombo()->setFocus();
      QTest::keyClick(window.sourceCombo(), Qt::Key_Up);
      QCOMPARE(session.spec().kind, SourceKind::simulator);
      QVERIFY(window.windowTitle().contains(QStringLiteral("simulator")));
      QCOMPARE(AcquisitionWorker::threads_alive(), 1);
    }
    // Live mice with none plugged in: the error is in the window, and the
    // previous run's thread is gone, not leaked.
    // (Down onto "Live mice" from the item above it: Key_End now reaches
    // "Connect to robot…", whose dialog would wait for an address.)
    auto* combo = window.sourceCombo();
    combo->setCurrentIndex(combo->findData(int(SourceKind::live)) - 1);  // not a user pick: no signal
    QTest::keyClick(combo, Qt::Key_Down);
    QCOMPARE(combo->currentData().toInt(), int(SourceKind::live));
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
