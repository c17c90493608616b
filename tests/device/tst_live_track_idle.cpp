// SPDX-License-Identifier: MIT
// Live `odomice track` while the mice are still (issue 4): a mouse that does
// not move sends nothing, yet a robot's runtime reading the rows must see
// that the robot stands still, so steps close on wall-clock time too. Three
// fake mice push the robot 0.3 m and then stay silent; the rows must go on
// past the motion's end, on the step grid, with the pose unchanged.
#include <QTest>

#include <algorithm>
#include <cmath>

#include "fake_mouse.hpp"
#include "offline_replay.hpp"
#include "umockdev_bed.hpp"

using namespace odomice::test;

class TestLiveTrackIdle : public QObject {
  Q_OBJECT
 private slots:
  void rows_continue_while_the_mice_are_still() {
    // umockdev_bed.hpp's push, as tst_live_cli's live track test: the
    // motion ends at stamp 6.292 s. The lead-in SYN_REPORT at 4.1 s makes
    // the replay of the motion end ~2.2 s after the nodes are opened; the
    // command runs 4 s, so ~1.5 s of stillness follow (less under load).
    const Bed bed(push_mice(), push_motion(4'100'000));
    const QString cal = bed.push_calibration();
    const QString trace = bed.path(QStringLiteral("live.trace"));
    const Run r = bed.run_track(cal, 4, trace);
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const auto lines = r.out.trimmed().split('\n');
    QVERIFY2(lines.size() > 100, r.out.constData());
    QVERIFY(lines[0].startsWith("t_s,x_m,y_m,phi_rad"));
    // Stillness starts once live track has READ the last frame, which is
    // later than its stamp when umockdev's replay threads fell behind (its
    // counts then land in the steps open when it arrives, and rows there
    // rightly move: seen 0.279 → 0.280 m at 50 ms past the stamped end under
    // load). The live trace (app/cli/live_trace.hpp) says when: the
    // estimator's clock at the first wall-clock advance after the last frame.
    const TraceReplay replay = replay_trace(cal, trace);
    QVERIFY2(replay.error.empty(), replay.error.c_str());
    QCOMPARE(replay.frames.size(), std::size_t{450});
    const double motion_end_s = std::max(kPushEndS, replay.all_read_us * 1e-6);
    double previous_t = -1.0;
    int idle_rows = 0;
    QList<QByteArray> at_end;  // the first row after the motion
    for (qsizetype i = 1; i < lines.size(); ++i) {
      const auto f = lines[i].split(',');
      const double t = f[0].toDouble();
      // One row per 10 ms step, in order, none skipped.
      if (previous_t >= 0) QVERIFY2(std::abs(t - previous_t - 0.010) < 1e-5, lines[i].constData());
      previous_t = t;
      if (t < motion_end_s + 0.05) continue;  // the last counts' steps close by then
      if (at_end.isEmpty()) at_end = f;
      ++idle_rows;
      // Standing still: the same pose as when the motion ended (to the last
      // printed digit).
      QVERIFY2(f[1] == at_end[1] && f[2] == at_end[2] && f[3] == at_end[3],
               qPrintable(QStringLiteral("row %1 moved from %2 (the first row after the motion, which ended at %3 s)")
                              .arg(QString::fromLatin1(lines[i]), QString::fromLatin1(at_end.join(',')))
                              .arg(motion_end_s, 0, 'f', 3)));
    }
    QVERIFY2(!at_end.isEmpty(), lines.back().constData());
    // It is the pushed pose. Accuracy is tst_live_cli's test; here only
    // offline_replay.hpp's loose bound (umockdev's replay threads drift).
    QVERIFY2(std::abs(at_end[1].toDouble() - kPushLengthM) < kLivePushBoundM, lines.back().constData());
    // Without wall-clock steps the rows stop at the motion's end (~0 idle
    // rows); with them, ~150 follow. 50 (0.5 s) leaves room for a loaded
    // machine starting the command late.
    qInfo("%d rows after the motion ended (last row t = %.3f s, motion ended at %.3f s, all read at %.3f s)",
          idle_rows, previous_t, kPushEndS, motion_end_s);
    QVERIFY2(idle_rows >= 50, qPrintable(QStringLiteral("%1 idle rows; last: %2").arg(idle_rows).arg(QString::fromLatin1(lines.back()))));
  }
};

QTEST_GUILESS_MAIN(TestLiveTrackIdle)
#include "tst_live_track_idle.moc"
