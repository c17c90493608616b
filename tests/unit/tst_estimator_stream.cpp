// SPDX-License-Identifier: MIT
// Stream tests of the Estimator on frames generated analytically from a
// known constant twist: time alignment across polling phases, still mice as
// measurements, removed / silent / dropped mice, outliers, step grid, and
// allocation-free push() (docs/design.md#time-alignment).
#include <QTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <new>
#include <numbers>
#include <vector>

#include "odomice/estimator.hpp"
#include "synthetic_mice.hpp"

// Counts every allocation of the process, so a test can assert that push()
// allocates nothing in steady state.
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow forms too (std::stable_sort's temporary buffer uses them):
// under ASan the library's own nothrow new would hand ASan memory to the
// free() below (alloc-dealloc-mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace odomice;
using namespace odomice::test;

namespace {


// The constant-twist drives (forward, arc, spin, diagonal arc) at each step
// period: the columns period_ms, vx, vy (m/s) and omega (rad/s).
void twist_rows(std::initializer_list<double> periods_ms) {
  QTest::addColumn<double>("period_ms");
  QTest::addColumn<double>("vx");
  QTest::addColumn<double>("vy");
  QTest::addColumn<double>("omega");
  for (double p : periods_ms) {
    const QByteArray ms = QByteArray::number(p) + " ms";
    QTest::newRow("forward " + ms) << p << 0.2 << 0.0 << 0.0;
    QTest::newRow("arc " + ms) << p << 0.15 << 0.0 << 0.6;
    QTest::newRow("spin " + ms) << p << 0.0 << 0.0 << -0.8;
    QTest::newRow("diagonal arc " + ms) << p << 0.1 << 0.05 << -0.3;
  }
}

}  // namespace

class TestEstimatorStream : public QObject {
  Q_OBJECT
 private slots:
  void constant_twist_data() {
    twist_rows({1.0, 10.0, 100.0});
  }
  void constant_twist() {
    QFETCH(double, period_ms);
    QFETCH(double, vx);
    QFETCH(double, vy);
    QFETCH(double, omega);
    const auto mice = three_mice();
    const Synth s = synthesize(mice, StepTwist{vx, vy, omega}, 3.0);
    EstimatorOptions o;
    o.period_s = period_ms * 1e-3;
    const Tracked r = track(mice, s.frames, o);
    const double err = position_error(r.pose, s.truth);
    const double herr = std::abs(wrap_angle(r.pose.phi_rad - s.truth.phi_rad));
    // Quantisation only: every cumulative count is within 0.5 count
    // (~8 µm) of the truth at its report, and per-step errors telescope, so
    // the end is within a few counts: 30 µm, 0.2 mrad (8 µm over 0.16 m
    // between mice, doubled).
    QVERIFY2(err < 30e-6, qPrintable(QStringLiteral("%1 um").arg(err * 1e6)));
    QVERIFY2(herr < 2e-4, qPrintable(QStringLiteral("%1 rad").arg(herr)));
    // Each step inside the motion (away from its start/end) recovers the
    // constant twist within quantisation: ≤ 2 counts per axis per boundary
    // pair (2·√2/63300 m ≈ 45 µm) and the same over the 0.16 m baseline.
    const double p_s = o.period_s;
    double worst_v = 0.0, worst_w = 0.0;
    std::size_t inside = 0;
    for (const Step& st : r.steps) {
      const double t0 = st.t_s - p_s - kStartUs * 1e-6 - kIdleS;
      if (t0 < 0.02 || st.t_s - kStartUs * 1e-6 - kIdleS > 3.0 - 0.02) continue;
      ++inside;
      worst_v = std::max(worst_v, std::hypot(st.twist.vx_m - vx * p_s, st.twist.vy_m - vy * p_s));
      worst_w = std::max(worst_w, std::abs(st.twist.omega_rad - omega * p_s));
      QCOMPARE(st.fitted_mice, std::size_t{3});  // no false outlier
    }
    QVERIFY(inside > 20);
    QVERIFY2(worst_v < 45e-6, qPrintable(QStringLiteral("%1 um").arg(worst_v * 1e6)));
    QVERIFY2(worst_w < 45e-6 / 0.16, qPrintable(QStringLiteral("%1 rad").arg(worst_w)));
  }

  void alignment_matters_at_short_steps() {
    // The paper's per-step binning at 1 ms: 125 Hz mice report in one step of
    // eight, so most steps see only some mice moving and the point-pair fit
    // is distorted; the aligned twist fit is not.
    const auto mice = three_mice();
    const Synth s = synthesize(mice, StepTwist{0.15, 0.0, 0.6}, 3.0);
    EstimatorOptions o;
    o.period_s = 0.001;
    const double twist = position_error(track(mice, s.frames, o).pose, s.truth);
    o.method = Method::paper;
    o.reject_outliers = false;
    const double paper = position_error(track(mice, s.frames, o).pose, s.truth);
    qInfo("1 ms steps, arc: twist %.4f mm, paper %.3f mm", twist * 1e3, paper * 1e3);
    // Measured: twist ~2.5 µm, paper ~0.22 mm; a factor 20 leaves margin.
    QVERIFY2(paper > 20 * twist,
             qPrintable(QStringLiteral("paper %1 mm, twist %2 mm").arg(paper * 1e3).arg(twist * 1e3)));
  }

  void step_grid_and_latency() {
    const auto mice = three_mice();
    const Synth s = synthesize(mice, StepTwist{0.2, 0.0, 0.3}, 1.0);
    EstimatorOptions o;
    o.period_s = 0.01;
    Estimator est(models(mice), {0, 1, 2}, o);
    std::vector<double> t;
    std::int64_t now = 0;
    bool late_enough = true;
    const StepCallback cb = [&](const Step& st) {
      t.push_back(st.t_s);
      // A step is closed only once every mouse's data up to its end is in:
      // the stream is past its end by at least the slowest report period (8 ms).
      if (now != 0 && static_cast<double>(now) * 1e-6 < st.t_s + 0.008) late_enough = false;
    };
    for (const Frame& f : s.frames) {
      now = f.t_us;
      est.push(f, cb);
    }
    now = 0;
    est.finish(cb);
    QVERIFY(late_enough);
    QVERIFY(t.size() > 100);
    const double first = s.frames.front().t_us * 1e-6;
    for (std::size_t i = 0; i < t.size(); ++i) {
      // On the grid t_first + n·period, consecutive, covering the last frame.
      const double n = (t[i] - first) / o.period_s;
      QVERIFY2(std::abs(n - std::round(n)) < 1e-6, qPrintable(QString::number(n)));
      if (i > 0) QVERIFY(std::abs(t[i] - t[i - 1] - o.period_s) < 1e-9);
    }
    QVERIFY(t.front() <= first);
    QVERIFY(t.back() >= s.frames.back().t_us * 1e-6);
  }

  void still_mouse_is_a_measurement() {
    // Spin about mouse 0's sensor: it never reports, which says "did not
    // move" — a measurement that pins the rotation centre. It stays active,
    // never silent, never an outlier.
    auto mice = three_mice();
    const Vec2 c = mice[0].model.position_m;
    const double w = 0.7;
    const StepTwist rate{w * c.y, -w * c.x, w};  // V + ω J c = 0
    const Synth s = synthesize(mice, rate, 2.0);
    for (const Frame& f : s.frames) QVERIFY(f.device != 0);
    EstimatorOptions o;
    const Tracked r = track(mice, s.frames, o);
    QVERIFY2(position_error(r.pose, s.truth) < 30e-6,
             qPrintable(QString::number(position_error(r.pose, s.truth))));
    for (const Step& st : r.steps) {
      QCOMPARE(st.active[0], std::uint8_t{1});
      QCOMPARE(st.health[0], MouseHealth::ok);
    }
  }

  void removed_mouse_is_excluded() {
    const auto mice = three_mice();
    const std::int64_t t_rm = kStartUs + 1'200'000, t_add = kStartUs + 2'400'000;
    Synth s = synthesize(mice, StepTwist{0.2, 0.0, 0.4}, 3.0, [&](std::size_t i, std::int64_t t) {
      return i != 2 || t < t_rm || t > t_add;
    });
    insert_sorted(s.frames, Frame{t_rm, 2, FrameKind::device_removed, 0, 0});
    insert_sorted(s.frames, Frame{t_add, 2, FrameKind::device_added, 0, 0});
    EstimatorOptions o;
    const Tracked r = track(mice, s.frames, o);
    std::size_t removed = 0;
    for (const Step& st : r.steps) {
      const bool gone = st.t_s > t_rm * 1e-6 + 0.01 && st.t_s < t_add * 1e-6;
      if (gone) {
        ++removed;
        QCOMPARE(st.health[2], MouseHealth::removed);
        QCOMPARE(st.active[2], std::uint8_t{0});
        QCOMPARE(st.fitted_mice, std::size_t{2});
      }
      if (st.t_s > t_add * 1e-6 + 0.05) QCOMPARE(st.active[2], std::uint8_t{1});
    }
    QVERIFY(removed > 100);
    // Two mice carry the track alone meanwhile: still quantisation-level.
    const double err = position_error(r.pose, s.truth);
    QVERIFY2(err < 50e-6, qPrintable(QStringLiteral("%1 um").arg(err * 1e6)));
  }

  void silent_mouse_is_flagged_and_excluded() {
    // Mouse 1 (500 Hz) lifted at 1.2 s (no marker, no frames) while the robot drives.
    const auto mice = three_mice();
    const std::int64_t t_lift = kStartUs + 1'200'000;
    const Synth s = synthesize(mice, StepTwist{0.2, 0.0, -0.3}, 3.0,
                               [&](std::size_t i, std::int64_t t) { return i != 1 || t < t_lift; });
    EstimatorOptions o;
    const Tracked r = track(mice, s.frames, o);
    bool flagged_in_time = false, silent_before = false;
    for (const Step& st : r.steps) {
      const double since = st.t_s - t_lift * 1e-6;
      if (since < 0.0 && st.health[1] == MouseHealth::silent) silent_before = true;
      // Every step that begins after the lift (its end >= one 10 ms step
      // later) has no counts of mouse 1 while the two moving others say it
      // moved ~130 counts, and mouse 1 has been quiet for > 2 of its 2 ms
      // periods: left out at once (kLiftCounts), until the end of the motion.
      if (since > 0.0101 && st.t_s < s.t_end_us * 1e-6 - kIdleS) {
        QVERIFY2(st.health[1] == MouseHealth::silent, qPrintable(QString::number(st.t_s)));
        QCOMPARE(st.active[1], std::uint8_t{0});
        flagged_in_time = true;
      }
    }
    QVERIFY(flagged_in_time);
    QVERIFY(!silent_before);
    // The lift falls inside a step: that step's partial disagreement (~70 µm)
    // is below the threshold (~160 µm), so it leaks into the heading once —
    // at most threshold / baseline ≈ 0.5 mrad, ~0.2 mm over the 0.36 m left.
    const double err = position_error(r.pose, s.truth);
    QVERIFY2(err < 0.25e-3, qPrintable(QStringLiteral("%1 um").arg(err * 1e6)));
  }

  void dropped_marker_excludes_nearby_counts() {
    // SYN_DROPPED on mouse 2 at 1.5 s: its reports of the last 5 ms are lost.
    const auto mice = three_mice();
    const std::int64_t t_drop = kStartUs + 1'500'000;
    Synth s = synthesize(mice, StepTwist{0.2, 0.0, 0.5}, 3.0, [&](std::size_t i, std::int64_t t) {
      return i != 2 || t <= t_drop - 5000 || t > t_drop;
    });
    insert_sorted(s.frames, Frame{t_drop, 2, FrameKind::dropped, 0, 0});
    EstimatorOptions o;
    o.reject_outliers = false;  // the marker alone must keep the lost counts out
    const Tracked r = track(mice, s.frames, o);
    bool excluded = false;
    for (const Step& st : r.steps) {
      const double dt = st.t_s - t_drop * 1e-6;
      if (dt >= 0.0 && dt < o.period_s) {
        QCOMPARE(st.active[2], std::uint8_t{0});
        excluded = true;
      }
      if (dt >= 0.0 && dt < kDroppedHealthS - 0.01) QCOMPARE(st.health[2], MouseHealth::dropped);
      if (dt > kDroppedHealthS + 0.05) QCOMPARE(st.health[2], MouseHealth::ok);
    }
    QVERIFY(excluded);
    const double err = position_error(r.pose, s.truth);
    QVERIFY2(err < 50e-6, qPrintable(QStringLiteral("%1 um").arg(err * 1e6)));
    // Without the marker the lost counts (~1 mm of mouse 2) corrupt the track.
    std::vector<Frame> no_marker;
    for (const Frame& f : s.frames)
      if (f.kind == FrameKind::motion) no_marker.push_back(f);
    const double bad = position_error(track(mice, no_marker, o).pose, s.truth);
    QVERIFY2(bad > 5 * err, qPrintable(QStringLiteral("%1 vs %2").arg(bad).arg(err)));
  }

  void outlier_is_rejected() {
    auto mice = three_mice();
    mice[1].scale = 1.2;  // 20 % too many counts
    const Synth s = synthesize(mice, StepTwist{0.2, 0.0, 0.3}, 3.0);
    EstimatorOptions o;
    const Tracked r = track(mice, s.frames, o);
    std::size_t moving = 0, flagged = 0;
    for (const Step& st : r.steps) {
      if (std::hypot(st.twist.vx_m, st.twist.vy_m) < 1e-3) continue;
      ++moving;
      flagged += st.outlier[1];
      QCOMPARE(st.outlier[0] + st.outlier[2], 0);
      if (st.outlier[1]) QCOMPARE(st.health[1], MouseHealth::outlier);
      // The good mice agree with the final fit within the threshold.
      QVERIFY(st.residual_m[0] <= st.threshold_m && st.residual_m[2] <= st.threshold_m);
    }
    QVERIFY(moving > 250);
    // Every moving step but the ones at the velocity jumps, where the timing
    // slack (the rate changed at an unknown time inside a report) covers it.
    QVERIFY2(flagged + 2 >= moving, qPrintable(QStringLiteral("%1 of %2").arg(flagged).arg(moving)));
    const double err = position_error(r.pose, s.truth);
    // The bad mouse leaks in only at the two velocity jumps (start, stop),
    // each ≤ 20 % of one step's motion (~0.4 mm) over the 0.16–0.3 m
    // baselines: ≤ ~2 mrad of heading, measured 0.36 mm at the end. Without
    // rejection it is 20x worse or more.
    QVERIFY2(err < 0.5e-3, qPrintable(QStringLiteral("%1 um").arg(err * 1e6)));
    o.reject_outliers = false;
    const Tracked all = track(mice, s.frames, o);
    QVERIFY2(position_error(all.pose, s.truth) > 20 * err,
             qPrintable(QString::number(position_error(all.pose, s.truth))));
    for (const Step& st : all.steps) QCOMPARE(st.outlier[1], std::uint8_t{0});
  }

  void unmapped_mouse_and_ignored_device() {
    // Device 2 mapped to -1: mouse 2 is never heard (health removed).
    const auto mice = three_mice();
    const Synth s = synthesize(mice, StepTwist{0.2, 0.0, 0.2}, 1.0);
    const Tracked r = track(mice, s.frames, EstimatorOptions{}, {0, 1, -1});
    for (const Step& st : r.steps) {
      QCOMPARE(st.health[2], MouseHealth::removed);
      QCOMPARE(st.active[2], std::uint8_t{0});
    }
    QVERIFY(position_error(r.pose, s.truth) < 50e-6);
  }

  // The provisional pose (estimator.hpp) at every frame, against the truth
  // at its stamp, while the time-aligned step pose lags by up to a step plus
  // the slowest report period. Inside the motion each mouse's extrapolated
  // count (its latest rate over < one period) is within ~1.5 counts per
  // axis of the truth (the rate of one 125 Hz report is ±1 count over its
  // period, plus 0.5 count of rounding): 1.5·√2/63300 m ≈ 34 µm per mouse;
  // the fit's translation is within that, its heading within 2 × 34 µm over
  // the mice's 0.16 m baseline ≈ 0.4 mrad, which over a step moves the
  // pose by < 10 µm. Bounds: 40 µm + the pose's own end error (30 µm, see
  // constant_twist) → 70 µm; 0.6 mrad. At the velocity jumps (start, stop)
  // a mouse's rate is stale for up to one 125 Hz period: ≤ v·8 ms per mouse.
  void provisional_pose_tracks_the_newest_frame_data() {
    twist_rows({1.0, 10.0});
  }
  void provisional_pose_tracks_the_newest_frame() {
    QFETCH(double, period_ms);
    QFETCH(double, vx);
    QFETCH(double, vy);
    QFETCH(double, omega);
    const auto mice = three_mice();
    const double motion_s = 2.0;
    const Synth s = synthesize(mice, StepTwist{vx, vy, omega}, motion_s);
    EstimatorOptions o;
    o.period_s = period_ms * 1e-3;
    Estimator est(models(mice), {0, 1, 2}, o);
    const StepCallback cb = [](const Step&) {};
    const double t_move = kStartUs * 1e-6 + kIdleS;
    auto truth_at = [&](double t_s) {
      const double tau = std::clamp(t_s - t_move, 0.0, motion_s);
      return integrate_se2(Pose2{}, StepTwist{vx * tau, vy * tau, omega * tau});
    };
    double worst_inside = 0, worst_heading = 0, worst_any = 0, worst_lag = 0;
    std::size_t inside = 0;
    for (const Frame& f : s.frames) {
      est.push(f, cb);
      const TimedPose p = est.provisional_pose();
      QCOMPARE(p.t_s, f.t_us * 1e-6);
      const Pose2 t = truth_at(p.t_s);
      const double e = position_error(p.pose, t), eh = std::abs(wrap_angle(p.pose.phi_rad - t.phi_rad));
      worst_any = std::max(worst_any, e);
      // Inside the motion, 10 ms away from the velocity jumps.
      if (p.t_s > t_move + 0.01 && p.t_s < t_move + motion_s - 0.01) {
        ++inside;
        worst_inside = std::max(worst_inside, e);
        worst_heading = std::max(worst_heading, eh);
        // Lag as the displacement of a point 0.2 m out (a spin moves no position).
        const Pose2 q = est.pose();
        worst_lag = std::max(worst_lag, position_error(q, t) + 0.2 * std::abs(wrap_angle(q.phi_rad - t.phi_rad)));
      }
    }
    qInfo("provisional vs truth: inside the motion %.1f um %.3f mrad, anywhere %.1f um; step pose lags up to %.0f um",
          worst_inside * 1e6, worst_heading * 1e3, worst_any * 1e6, worst_lag * 1e6);
    QVERIFY(inside > 300);
    QVERIFY2(worst_inside < 70e-6, qPrintable(QStringLiteral("%1 um").arg(worst_inside * 1e6)));
    QVERIFY2(worst_heading < 6e-4, qPrintable(QStringLiteral("%1 rad").arg(worst_heading)));
    // Near the jumps: one 125 Hz period of stale rate on one mouse moves the
    // fit by less than v·8 ms (translation, plus the heading over the lever).
    const double v_max = std::hypot(vx, vy) + std::abs(omega) * 0.21;  // fastest sensor
    QVERIFY2(worst_any < v_max * 0.008, qPrintable(QStringLiteral("%1 um").arg(worst_any * 1e6)));
    // The step pose is older: it lags by up to a step + 8 ms of motion, so
    // the provisional pose is the newer estimate (not vacuous).
    QVERIFY2(worst_lag > 5 * (worst_inside + 0.2 * worst_heading),
             qPrintable(QStringLiteral("lag %1 um").arg(worst_lag * 1e6)));
    // Once every step is closed, nothing is pending: it is the step pose.
    est.finish(cb);
    const TimedPose end = est.provisional_pose();
    QVERIFY2(position_error(end.pose, est.pose()) < 1e-12 && std::abs(end.pose.phi_rad - est.pose().phi_rad) < 1e-12,
             qPrintable(QStringLiteral("%1 um").arg(position_error(end.pose, est.pose()) * 1e6)));
  }

  // Faults: a 20 % scale mouse, a glitch report (±32767), a dropped marker,
  // an unplug mid-motion, a mouse never heard. The provisional pose stays
  // finite; inside the motion within the fault's effect on the step pose
  // itself (outlier_is_rejected bounds it at 0.5 mm) plus the extrapolation
  // error above (70 µm): 0.6 mm; at the velocity jumps within v·8 ms as
  // above (2.1 mm at 0.2 m/s and 0.3 rad/s 0.21 m out).
  void provisional_pose_is_finite_under_faults_data() {
    QTest::addColumn<QString>("fault");
    for (const char* f : {"scale", "glitch", "dropped", "removed", "unmapped"}) QTest::newRow(f) << QString::fromLatin1(f);
  }
  void provisional_pose_is_finite_under_faults() {
    QFETCH(QString, fault);
    auto mice = three_mice();
    if (fault == QStringLiteral("scale")) mice[1].scale = 1.2;
    const double motion_s = 2.0, vx = 0.2, omega = 0.3;
    Synth s = synthesize(mice, StepTwist{vx, 0.0, omega}, motion_s);
    const std::int64_t mid = kStartUs + static_cast<std::int64_t>((kIdleS + 1.0) * 1e6);
    if (fault == QStringLiteral("glitch")) insert_sorted(s.frames, Frame{mid, 1, FrameKind::motion, 32767, -32767});
    if (fault == QStringLiteral("dropped")) insert_sorted(s.frames, Frame{mid, 2, FrameKind::dropped, 0, 0});
    if (fault == QStringLiteral("removed")) {
      s.frames.erase(std::remove_if(s.frames.begin(), s.frames.end(),
                                    [&](const Frame& f) { return f.device == 0 && f.t_us > mid; }),
                     s.frames.end());
      insert_sorted(s.frames, Frame{mid, 0, FrameKind::device_removed, 0, 0});
    }
    Estimator est(models(mice), fault == QStringLiteral("unmapped") ? std::vector<int>{0, -1, 2} : std::vector<int>{0, 1, 2},
                  EstimatorOptions{});
    const StepCallback cb = [](const Step&) {};
    const double t_move = kStartUs * 1e-6 + kIdleS;
    double worst = 0.0, worst_inside = 0.0;
    for (const Frame& f : s.frames) {
      est.push(f, cb);
      const TimedPose p = est.provisional_pose();
      QVERIFY(std::isfinite(p.pose.x_m) && std::isfinite(p.pose.y_m) && std::isfinite(p.pose.phi_rad));
      const double tau = std::clamp(p.t_s - t_move, 0.0, motion_s);
      const double e = position_error(p.pose, integrate_se2(Pose2{}, StepTwist{vx * tau, 0.0, omega * tau}));
      worst = std::max(worst, e);
      if (p.t_s > t_move + 0.01 && p.t_s < t_move + motion_s - 0.01) worst_inside = std::max(worst_inside, e);
    }
    qInfo("%s: provisional pose at most %.0f um from the truth inside the motion, %.0f um anywhere",
          qPrintable(fault), worst_inside * 1e6, worst * 1e6);
    QVERIFY2(worst_inside < 0.6e-3, qPrintable(QStringLiteral("%1 um").arg(worst_inside * 1e6)));
    QVERIFY2(worst < 2.1e-3, qPrintable(QStringLiteral("%1 um").arg(worst * 1e6)));
  }

  void push_does_not_allocate() {
    const auto mice = three_mice();
    const Synth s = synthesize(mice, StepTwist{0.2, 0.0, 0.3}, 3.0);
    for (Method m : {Method::twist, Method::paper}) {
      EstimatorOptions o;
      o.period_s = 0.001;
      o.method = m;
      Estimator est(models(mice), {0, 1, 2}, o);
      std::size_t steps = 0;
      const StepCallback cb = [&](const Step&) { ++steps; };
      const std::size_t warm = s.frames.size() / 4;
      for (std::size_t i = 0; i < warm; ++i) est.push(s.frames[i], cb);
      const long before = g_allocations.load();
      double sink = 0.0;
      for (std::size_t i = warm; i < s.frames.size(); ++i) {
        est.push(s.frames[i], cb);
        sink += est.provisional_pose().pose.x_m;  // provisional_pose() neither
      }
      QVERIFY(std::isfinite(sink));
      const long during = g_allocations.load() - before;
      QVERIFY(steps > 1000);
      QVERIFY2(during == 0, qPrintable(QStringLiteral("%1 allocations in steady state").arg(during)));
    }
  }
};

QTEST_GUILESS_MAIN(TestEstimatorStream)
#include "tst_estimator_stream.moc"
