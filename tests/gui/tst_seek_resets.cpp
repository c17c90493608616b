// SPDX-License-Identifier: GPL-3.0-or-later
// Seeks back and forth, pose resets and source switches: the history the
// views draw stays consistent with what the acquisition thread did.
//
// A crash was once seen in TrackHistory::path_index_at called from
// PathView::refresh: the history's path starts, steps and path points must
// agree whatever order seeks, resets and drains come in. Two tiers:
//  - the hand-over protocol without threads (StepBatch / StepBuffer /
//    TrackHistory, rounds built as AcquisitionWorker builds them): the cases
//    where a pose reset used to be lost — a round that ended right after the
//    reset, two resets within one tick, a seek back to a checkpoint taken
//    just after a reset — checked against the reset count the worker has;
//  - the real session (simulator, recording; 3 and 4 mice) driven by a
//    seeded random sequence of seeks, resets, pauses, speed changes and
//    source switches, with a PathView and the time plots refreshed on every
//    update; after each, TrackHistory::check() (every invariant the views
//    rely on), every path_index_at() within the path, the time plots holding
//    exactly the history's steps, and no jump inside one path (a lost reset
//    shows as a jump back to the origin: the estimator restarted at (0, 0)
//    while the drawn path went on).
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>
#include <random>

#include "gui_test_support.hpp"
#include "model/step_buffer.hpp"
#include "model/track_history.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/simulator.hpp"
#include "tracking_session.hpp"
#include "views/path_view.hpp"
#include "views/residual_plot.hpp"
#include "views/twist_plot.hpp"

using namespace odomice;
using namespace odomice::ui;

namespace {

constexpr std::size_t kMice = 2;

std::vector<MouseModel> two_mice() {
  std::vector<MouseModel> mice(kMice);
  mice[0].position_m = {0.1, 0.0};
  mice[1].position_m = {-0.1, 0.0};
  return mice;
}

// One worker round: steps [first, first + n) along x (1 mm per step, from
// `x0_m`), and a pose reset before its first step when `reset`.
StepBatch round_of(std::size_t first, std::size_t n, bool reset, double x0_m = 0.0) {
  StepBatch b(kMice);
  b.first_step = first;
  if (reset) b.reset_at = 0;
  for (std::size_t s = 0; s < n; ++s) {
    StepRow row;
    row.t_s = 0.01 * double(first + s + 1);
    row.pose = {x0_m + 1e-3 * double(s + 1), 0.0, 0.0};
    row.duration_s = 0.01;
    b.steps.push_back(row);
    for (std::size_t m = 0; m < kMice; ++m) {
      b.residual_m.push_back(0.0);
      b.health.push_back(MouseHealth::ok);
      b.outlier.push_back(0);
    }
  }
  b.frames_total = 1;
  return b;
}

// A seek back's round: resumed from a checkpoint of `steps` steps and
// `resets` resets, then `n` re-run steps.
StepBatch seek_back_to(std::size_t steps, std::size_t resets, std::size_t n, double x0_m) {
  StepBatch b = round_of(steps, n, false, x0_m);
  b.truncate_to = long(steps);
  b.truncate_resets = resets;
  return b;
}

// The consumer's side of one tick, as TrackingSession::take does it.
void drain_into(StepBuffer& buffer, TrackHistory& history) {
  StepBatch batch;
  buffer.drain(batch);
  if (batch.truncate_to >= 0) history.truncate(std::size_t(batch.truncate_to), batch.truncate_resets);
  history.append(batch);
}

void produce(StepBuffer& buffer, const StepBatch& round) {
  buffer.produce([&round](StepBatch& pending) { pending.merge(round); });
}

// The largest distance between consecutive finest-level points of the
// current path (level 0 keeps a point every millimetre or so).
double largest_jump_m(const PathDecimator& path) {
  const auto& level = path.level(0);
  double worst = 0.0;
  for (std::size_t i = 1; i < level.x_m.size(); ++i)
    worst = std::max(worst, std::hypot(level.x_m[i] - level.x_m[i - 1], level.y_m[i] - level.y_m[i - 1]));
  if (!level.x_m.empty()) worst = std::max(worst, std::hypot(path.last_x_m() - level.x_m.back(), path.last_y_m() - level.y_m.back()));
  return worst;
}

}  // namespace

class TestSeekResets : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QStandardPaths::setTestModeEnabled(true);
  }

  // --- the hand-over protocol ----------------------------------------------

  void reset_at_the_end_of_a_round_restarts_the_path() {
    // The round that took the reset emitted no step (a 4 ms paced round is
    // shorter than a 10 ms step), and the GUI drained right then.
    StepBuffer buffer(kMice);
    TrackHistory history;
    history.reset(two_mice());
    produce(buffer, round_of(0, 10, false));
    produce(buffer, round_of(10, 0, true));
    drain_into(buffer, history);
    QCOMPARE(history.pose_resets(), std::size_t{1});
    produce(buffer, round_of(10, 5, false));
    drain_into(buffer, history);
    QCOMPARE(history.pose_resets(), std::size_t{1});
    QCOMPARE(history.path().appended(), std::size_t{5});  // the new path: the 5 steps since the reset
    QVERIFY2(history.check().empty(), history.check().c_str());
  }

  void two_resets_in_one_tick_are_both_kept() {
    StepBuffer buffer(kMice);
    TrackHistory history;
    history.reset(two_mice());
    produce(buffer, round_of(0, 10, false));
    produce(buffer, round_of(10, 3, true));
    produce(buffer, round_of(13, 3, true));
    drain_into(buffer, history);
    QCOMPARE(history.pose_resets(), std::size_t{2});
    QCOMPARE(history.path().appended(), std::size_t{3});
    QVERIFY2(history.check().empty(), history.check().c_str());
  }

  void seek_back_to_a_checkpoint_right_after_a_reset() {
    // Steps 0..99 drawn; then steps 100..119, a round that only reset (the
    // checkpoint "120 steps, 1 reset" is taken after it), 30 steps, and a
    // seek back to that checkpoint re-running 10 steps — all in one tick.
    // The reset sits exactly at the cut: the checkpoint's count says it stays.
    for (const std::size_t checkpoint_resets : {std::size_t{0}, std::size_t{1}}) {
      StepBuffer buffer(kMice);
      TrackHistory history;
      history.reset(two_mice());
      produce(buffer, round_of(0, 100, false));
      drain_into(buffer, history);
      produce(buffer, round_of(100, 20, false, 0.1));
      produce(buffer, round_of(120, 0, checkpoint_resets == 1));
      produce(buffer, round_of(120, 30, false));
      produce(buffer, seek_back_to(120, checkpoint_resets, 10, 0.0));
      drain_into(buffer, history);
      QCOMPARE(history.size(), std::size_t{130});
      QCOMPARE(history.pose_resets(), checkpoint_resets);
      // With the reset: a path of the 10 re-run steps; without: the run's
      // 130 steps and its origin point.
      QCOMPARE(history.path().appended(), checkpoint_resets == 1 ? std::size_t{10} : std::size_t{131});
      QVERIFY2(history.check().empty(), history.check().c_str());
    }
  }

  void seek_back_to_the_start_of_a_tick_after_a_reset() {
    // The cut is at the first step of the pending batch (the truncation
    // passes on to the history), and the reset before it came in that batch.
    StepBuffer buffer(kMice);
    TrackHistory history;
    history.reset(two_mice());
    produce(buffer, round_of(0, 120, false));
    drain_into(buffer, history);
    produce(buffer, round_of(120, 0, true));
    produce(buffer, round_of(120, 30, false));
    produce(buffer, seek_back_to(120, 1, 10, 0.0));
    drain_into(buffer, history);
    QCOMPARE(history.size(), std::size_t{130});
    QCOMPARE(history.pose_resets(), std::size_t{1});
    QCOMPARE(history.path().appended(), std::size_t{10});
    QVERIFY2(history.check().empty(), history.check().c_str());
    // And back before the reset: it is forgotten, the path is the run's again.
    produce(buffer, seek_back_to(50, 0, 5, 0.05));
    drain_into(buffer, history);
    QCOMPARE(history.size(), std::size_t{55});
    QCOMPARE(history.pose_resets(), std::size_t{0});
    QCOMPARE(history.path().appended(), std::size_t{56});
    QVERIFY2(history.check().empty(), history.check().c_str());
  }

  void path_index_stays_within_the_path() {
    // Any time at all (before the run, after it, NaN, the recent-track
    // window of a stream clock far ahead) gives an index within the path.
    TrackHistory history;
    QCOMPARE(history.path_index_at(1.0), std::size_t{0});  // before reset()
    history.reset(two_mice());
    StepBatch b = round_of(0, 50, false);
    b.reset_at = 20;
    history.append(b);
    for (const double t : {-1e300, -120.0, 0.0, 0.2, 0.25, 0.5, 1e300, std::numeric_limits<double>::quiet_NaN()}) {
      const std::size_t i = history.path_index_at(t);
      QVERIFY2(i <= history.path().appended(), qPrintable(QStringLiteral("t %1: %2 of %3").arg(t).arg(i).arg(history.path().appended())));
    }
    QCOMPARE(history.path_index_at(0.0), std::size_t{0});
    QCOMPARE(history.path_index_at(1e300), history.path().appended());
  }

  // --- the real session -------------------------------------------------------

  void random_seeks_resets_and_switches() {
    const std::string cal = dir_.filePath(QStringLiteral("cal.json")).toStdString();
    QVERIFY(save_calibration(calibration_of(default_simulated_robot()), cal).ok());
    const std::string rec = dir_.filePath(QStringLiteral("square.yaml")).toStdString();
    QVERIFY(gui_test::write_simulated_recording(rec, Scenario::square, 3));
    std::vector<SourceSpec> sources(3);
    sources[0].simulation.duration_s = 90.0;  // 4 mice, 125–1000 Hz
    sources[1].simulator_mice_path = ODOMICE_RESOURCES_DIR "/mice/three-ideal-125hz.json";
    sources[1].simulation.duration_s = 60.0;
    sources[2].kind = SourceKind::recording;
    sources[2].recording_path = rec;
    sources[2].calibration_path = cal;

    TrackingSession session;
    session.setRefreshInterval(10);  // more ticks: more interleavings per second
    PathView view(&session);
    ResidualPlot residuals(&session);
    TwistPlot twist(&session);
    view.resize(700, 500);
    view.show();
    connect(&session, &TrackingSession::sourceChanged, &view, &PathView::sourceChanged);
    connect(&session, &TrackingSession::sourceChanged, &residuals, &TimePlot::sourceChanged);
    connect(&session, &TrackingSession::sourceChanged, &twist, &TimePlot::sourceChanged);
    QString broken, ops;
    std::size_t updates = 0, restarts_seen = 0, truncations_seen = 0;
    std::size_t last_revision = 0;
    connect(&session, &TrackingSession::updated, this, [&] {
      view.refresh();
      residuals.refresh();
      twist.refresh();
      ++updates;
      if (!broken.isEmpty()) return;
      const TrackHistory& h = session.history();
      if (const std::string why = h.check(); !why.empty()) broken = QString::fromStdString(why);
      const std::size_t points = h.path().appended();
      for (const double t : {session.streamTimeS() - PathView::kRecentTracksS, session.streamTimeS(), -1.0, 1e9})
        if (h.path_index_at(t) > points)
          broken = QStringLiteral("path_index_at(%1) = %2 of %3 points").arg(t).arg(h.path_index_at(t)).arg(points);
      // The time plots hold exactly the history's steps (threshold + one graph per mouse).
      if (residuals.graphCount() != int(h.mouse_count()) + 1 || residuals.graph(0)->dataCount() != int(h.size()) ||
          twist.graph(0)->dataCount() != int(h.size()))
        broken = QStringLiteral("time plots: %1 / %2 points for %3 steps")
                     .arg(residuals.graphCount() ? residuals.graph(0)->dataCount() : -1)
                     .arg(twist.graph(0)->dataCount())
                     .arg(h.size());
      // 10 ms steps of a robot under 1 m/s: consecutive points are
      // millimetres apart; 5 cm would be a path that missed a restart.
      if (const double jump = largest_jump_m(h.path()); jump > 0.05)
        broken = QStringLiteral("a %1 m jump inside one path (%2 resets, %3 steps, t %4, last ops: %5)")
                     .arg(jump).arg(h.pose_resets()).arg(h.size()).arg(session.streamTimeS()).arg(ops.right(300));
      restarts_seen = std::max(restarts_seen, h.pose_resets());
      if (h.revision() != last_revision) ++truncations_seen;
      last_revision = h.revision();
    });

    std::mt19937 rng(20261216);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::size_t source = 0, seeks = 0, resets = 0, switches = 0;
    QVERIFY(session.open(sources[source]).ok());
    session.setSpeed(16.0);
    QElapsedTimer clock;
    clock.start();
    for (int op = 0; op < 400 && broken.isEmpty() && clock.elapsed() < 18000; ++op) {
      const double r = unit(rng);
      if (r < 0.40) {
        // Back or forth, anywhere in what was seen so far and a little beyond.
        const double start = session.startTimeS();
        const double span = std::max(session.endTimeS() - start, 1.0);
        const double to = start + unit(rng) * span * 1.05;
        ops += QStringLiteral(" seek %1->%2").arg(session.streamTimeS(), 0, 'f', 2).arg(to, 0, 'f', 2);
        session.seek(to);
        ++seeks;
      } else if (r < 0.70) {
        session.resetPose();
        ops += QStringLiteral(" reset@%1").arg(session.streamTimeS(), 0, 'f', 2);
        ++resets;
      } else if (r < 0.80) {
        session.setPaused(!session.isPaused());
        ops += session.isPaused() ? QStringLiteral(" pause") : QStringLiteral(" play");
      } else if (r < 0.90) {
        const double speeds[] = {0.25, 1.0, 4.0, 16.0, 0.0};
        session.setSpeed(speeds[rng() % 5]);
      } else if (r < 0.94) {
        source = (source + 1 + rng() % 2) % sources.size();
        QVERIFY(session.open(sources[source]).ok());
        ops += QStringLiteral(" open%1").arg(source);
        ++switches;
      }
      QTest::qWait(int(rng() % 40));
    }
    session.setPaused(false);
    session.setSpeed(0.0);
    QTest::qWait(200);
    session.drain();
    QVERIFY2(broken.isEmpty(), qPrintable(broken));
    qInfo("%zu updates, %zu seeks, %zu resets asked, %zu switches; up to %zu resets in a path's history, %zu rewrites",
          updates, seeks, resets, switches, restarts_seen, truncations_seen);
    // The sequence did what it is for (it cannot pass by doing nothing).
    QVERIFY(updates > 100);
    QVERIFY(seeks > 20 && resets > 20 && switches >= 3);
    QVERIFY(restarts_seen >= 1);
    QVERIFY(truncations_seen >= 5);
    session.close();
  }

 private:
  QTemporaryDir dir_;
};

QTEST_MAIN(TestSeekResets)
#include "tst_seek_resets.moc"
