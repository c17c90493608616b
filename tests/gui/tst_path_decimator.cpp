// SPDX-License-Identifier: GPL-3.0-or-later
// PathDecimator (what the path view draws), TrackHistory's truncation and
// outlier marks, FrameLog (what a seek back re-reads) and MouseActivity
// (which row lights up): numbers against constructed paths and activity.
#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

#include "model/mouse_activity.hpp"
#include "model/path_decimator.hpp"
#include "model/sleeve_simplifier.hpp"
#include "model/track_history.hpp"
#include "odomice/frame_log.hpp"
#include "views/cached_curve.hpp"

using namespace odomice::ui;
using odomice::FrameLog;

namespace {

// Distance from (px, py) to the polyline.
double distance_to_polyline(double px, double py, const std::vector<double>& x, const std::vector<double>& y) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double dx = x[i + 1] - x[i], dy = y[i + 1] - y[i];
    const double l2 = dx * dx + dy * dy;
    const double t = l2 > 0 ? std::clamp(((px - x[i]) * dx + (py - y[i]) * dy) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(px - x[i] - t * dx, py - y[i] - t * dy));
  }
  return best;
}

// A random walk of n points, 1–3 mm steps with turns (what a path looks like
// to the decimator, at several levels).
void random_walk(std::size_t n, std::vector<double>& x, std::vector<double>& y, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> turn(-0.3, 0.3), step(1e-3, 3e-3);
  double px = 0, py = 0, heading = 0;
  for (std::size_t i = 0; i < n; ++i) {
    heading += turn(rng);
    px += step(rng) * std::cos(heading);
    py += step(rng) * std::sin(heading);
    x.push_back(px);
    y.push_back(py);
  }
}

// Distance from (px, py) to the segment (ax, ay)–(bx, by).
double distance_to_segment(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}

// Runs `x, y` through a sleeve of tolerance `tol`; returns the worst distance
// of a dropped point to the drawn segment over it (kept points, then the
// pending end), and the number of points drawn.
double sleeve_worst_m(const std::vector<double>& x, const std::vector<double>& y, double tol, std::size_t& drawn) {
  SleeveSimplifier sleeve(tol);
  std::vector<std::size_t> kept;
  double kx, ky;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (sleeve.add(x[i], y[i], kx, ky)) {
      // The kept point is this one (the first) or the previous one.
      const std::size_t at = kept.empty() ? i : i - 1;
      if (x[at] != kx || y[at] != ky) return INFINITY;
      kept.push_back(at);
    }
  }
  if (sleeve.pending(kx, ky)) kept.push_back(x.size() - 1);
  drawn = kept.size();
  double worst = 0;
  for (std::size_t k = 0; k + 1 < kept.size(); ++k)
    for (std::size_t i = kept[k] + 1; i < kept[k + 1]; ++i)
      worst = std::max(worst, distance_to_segment(x[i], y[i], x[kept[k]], y[kept[k]], x[kept[k + 1]], y[kept[k + 1]]));
  return worst;
}

bool same_levels(const PathDecimator& a, const PathDecimator& b) {
  if (a.appended() != b.appended() || a.last_x_m() != b.last_x_m() || a.last_y_m() != b.last_y_m()) return false;
  for (std::size_t k = 0; k < a.level_count(); ++k)
    if (a.level(k).x_m != b.level(k).x_m || a.level(k).y_m != b.level(k).y_m || a.level(k).index != b.level(k).index)
      return false;
  return true;
}

// `steps` steps of a robot driving a circle, 4 mice; mouse 2 is an outlier
// in every step s with s % 7 < 3, mouse 0 in step 100; a pose reset before
// step `reset_at` (-1: none).
odomice::ui::StepBatch circle_steps(std::size_t from, std::size_t to, long reset_at = -1) {
  odomice::ui::StepBatch b(4);
  for (std::size_t s = from; s < to; ++s) {
    odomice::ui::StepRow row;
    row.t_s = 0.01 * double(s + 1);
    const double a = 0.002 * double(s);
    row.pose = {std::sin(a), 1.0 - std::cos(a), a};
    row.duration_s = 0.01;
    b.steps.push_back(row);
    for (std::size_t m = 0; m < 4; ++m) {
      b.residual_m.push_back(1e-4 * double(m));
      const bool out = (m == 2 && s % 7 < 3) || (m == 0 && s == 100);
      b.outlier.push_back(out ? 1 : 0);
      b.health.push_back(out ? odomice::MouseHealth::outlier : odomice::MouseHealth::ok);
    }
  }
  if (reset_at >= 0) b.reset_at = reset_at - long(from);
  return b;
}

std::vector<odomice::MouseModel> four_mice() {
  std::vector<odomice::MouseModel> mice(4);
  const double pos[4][2] = {{0.1, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}, {0.1, -0.1}};
  for (std::size_t i = 0; i < 4; ++i) mice[i].position_m = {pos[i][0], pos[i][1]};
  return mice;
}

bool same_history(const TrackHistory& a, const TrackHistory& b, QString& why) {
  why.clear();
  if (a.size() != b.size()) why = QStringLiteral("size %1 vs %2").arg(a.size()).arg(b.size());
  else if (a.t_s() != b.t_s()) why = QStringLiteral("times differ");
  else if (!same_levels(a.path(), b.path())) why = QStringLiteral("paths differ");
  else if (a.pose_resets() != b.pose_resets()) why = QStringLiteral("resets %1 vs %2").arg(a.pose_resets()).arg(b.pose_resets());
  else if (a.outliers().size() != b.outliers().size())
    why = QStringLiteral("marks %1 vs %2").arg(a.outliers().size()).arg(b.outliers().size());
  for (std::size_t i = 0; why.isEmpty() && i < a.mouse_count(); ++i)
    if (!same_levels(a.mouse_track(i), b.mouse_track(i))) why = QStringLiteral("track %1 differs").arg(i);
  for (std::size_t i = 0; why.isEmpty() && i < a.outliers().size(); ++i) {
    const auto &p = a.outliers()[i], &q = b.outliers()[i];
    if (p.step != q.step || p.mouse != q.mouse || p.x_m != q.x_m || p.y_m != q.y_m) why = QStringLiteral("mark %1 differs").arg(i);
  }
  return why.isEmpty();
}

}  // namespace

class TestPathDecimator : public QObject {
  Q_OBJECT
 private slots:
  void circle_stays_within_twice_the_tolerance() {
    // 20 000 points on a 1 m circle (0.3 mm apart). Every original point must
    // lie within 2 · tolerance of the drawn level (the documented bound), and
    // the level must be far smaller than the input.
    PathDecimator d(0.25e-3, 10);
    std::vector<double> x, y;
    const int n = 20000;
    for (int i = 0; i <= n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      x.push_back(std::cos(a));
      y.push_back(std::sin(a));
      d.append(x.back(), y.back());
    }
    const double m_per_px = 4e-3;  // a 1 m circle on ~500 px
    std::vector<double> dx, dy;
    d.points(m_per_px, dx, dy);
    const auto& level = d.level_for(m_per_px);
    QVERIFY(level.tolerance_m <= m_per_px);
    QVERIFY2(dx.size() < 3000, qPrintable(QString::number(dx.size())));
    QVERIFY(dx.size() > 2 * std::numbers::pi / (2 * level.tolerance_m));  // not over-decimated
    double worst = 0;
    for (int i = 0; i <= n; i += 7) worst = std::max(worst, distance_to_polyline(x[i], y[i], dx, dy));
    QVERIFY2(worst <= 2 * level.tolerance_m, qPrintable(QStringLiteral("%1 > 2 × %2").arg(worst).arg(level.tolerance_m)));
    // The drawn path reaches the newest point.
    QCOMPARE(dx.back(), x.back());
    QCOMPARE(dy.back(), y.back());
  }

  void straight_line_keeps_one_point_per_tolerance() {
    // Binary fractions, so distances are exact: tolerance 2^-10 m (~1 mm),
    // points every 2^-13 m along 1 m.
    PathDecimator d(std::ldexp(1.0, -10), 4);
    for (int i = 0; i <= 8192; ++i) d.append(std::ldexp(double(i), -13), 0.0);
    // Level k keeps a point every tolerance_k: 1 m / 2^-10 m + the first point.
    QCOMPARE(d.level(0).x_m.size(), std::size_t(1025));
    QCOMPARE(d.level(3).x_m.size(), std::size_t(129));
    QCOMPARE(&d.level_for(1e-4), &d.level(0));  // finer than any level: the finest
    QCOMPARE(&d.level_for(1.0), &d.level(3));
  }

  void truncate_equals_appending_fewer() {
    // A seek back cuts the path at a checkpoint: the levels must be exactly
    // those of a decimator that only ever saw the first n points, and stay
    // so when the same points follow again.
    std::vector<double> x, y;
    random_walk(50000, x, y, 7);
    PathDecimator all(0.25e-3, 10), first(0.25e-3, 10);
    for (std::size_t i = 0; i < x.size(); ++i) all.append(x[i], y[i]);
    const std::size_t n = 31234;
    for (std::size_t i = 0; i < n; ++i) first.append(x[i], y[i]);
    const auto rewrites = all.rewrites();
    all.truncate(n, x[n - 1], y[n - 1]);
    QVERIFY(all.rewrites() > rewrites);  // views copying only new points must start over
    QVERIFY(same_levels(all, first));
    QVERIFY(all.level(6).x_m.size() > 10);  // coarse levels were cut too, not only level 0
    for (std::size_t i = n; i < x.size(); ++i) {
      all.append(x[i], y[i]);
      first.append(x[i], y[i]);
    }
    QVERIFY(same_levels(all, first));
  }

  void points_since_starts_at_the_index() {
    // A recent-window mouse track: the drawn points are the level's points
    // whose append index is >= first, then the newest point.
    std::vector<double> x, y;
    random_walk(20000, x, y, 3);
    PathDecimator d(1e-3, 8);
    for (std::size_t i = 0; i < x.size(); ++i) d.append(x[i], y[i]);
    const double m_per_px = 2e-3;
    const auto& level = d.level_for(m_per_px, 2.0);
    std::vector<double> px, py;
    d.points_since(15000, m_per_px, px, py, 2.0);
    const auto first = std::lower_bound(level.index.begin(), level.index.end(), 15000u) - level.index.begin();
    QVERIFY(level.index[std::size_t(first)] >= 15000u && level.index[std::size_t(first) - 1] < 15000u);
    QCOMPARE(px.front(), level.x_m[std::size_t(first)]);
    QCOMPARE(px.size(), level.x_m.size() - std::size_t(first) + (level.index.back() == 19999u ? 0 : 1));
    QCOMPARE(px.back(), x.back());
  }

  void sleeve_bounds_the_deviation_and_drops_most_of_an_arc() {
    // The drawn curve (CachedCurve feeds the level through a sleeve): every
    // dropped point within √2 · tol of the segment drawn over it (the
    // documented bound), on a random walk, a circle and a path that turns
    // back on itself; on a 1 m arc at 1 mm spacing with tol 0.5 mm, chords
    // may be √(8 · R · tol) = 63 mm long: at least 20× fewer points.
    const double tol = 0.5e-3;
    std::vector<double> x, y;
    random_walk(50000, x, y, 7);
    std::size_t drawn = 0;
    double worst = sleeve_worst_m(x, y, tol, drawn);
    QVERIFY2(worst <= std::sqrt(2.0) * tol, qPrintable(QStringLiteral("walk: %1 m").arg(worst)));
    QVERIFY(drawn < x.size());
    x.clear();
    y.clear();
    for (int i = 0; i <= 6283; ++i) {
      x.push_back(std::cos(i * 1e-3));
      y.push_back(std::sin(i * 1e-3));
    }
    worst = sleeve_worst_m(x, y, tol, drawn);
    QVERIFY2(worst <= std::sqrt(2.0) * tol, qPrintable(QStringLiteral("circle: %1 m").arg(worst)));
    QVERIFY2(drawn * 20 <= x.size(), qPrintable(QStringLiteral("circle: %1 of %2 points").arg(drawn).arg(x.size())));
    // Forward 1 m, back 0.5 m on the same line, then sideways: the turn at
    // 1 m must be drawn (a cone alone would skip it: same direction).
    x.clear();
    y.clear();
    for (int i = 0; i <= 1000; ++i) x.push_back(i * 1e-3), y.push_back(0.0);
    for (int i = 1; i <= 500; ++i) x.push_back(1.0 - i * 1e-3), y.push_back(0.0);
    for (int i = 1; i <= 300; ++i) x.push_back(0.5), y.push_back(i * 1e-3);
    worst = sleeve_worst_m(x, y, tol, drawn);
    QVERIFY2(worst <= std::sqrt(2.0) * tol, qPrintable(QStringLiteral("turn back: %1 m").arg(worst)));
    QVERIFY2(drawn <= 6, qPrintable(QString::number(drawn)));  // start, turn, corner, end (+ at most two)
  }

  void drawn_arcs_look_round() {
    // What the path view strokes for an estimated path on an arc of
    // R = 0.3 m sampled every 2 mm (0.2 m/s in 10 ms steps) at 2 mm/px (a
    // 1.6 m run): the level for kDrawTolerancePx, then the sleeve at
    // kFineSleeveFraction of its tolerance. Each vertex may turn at most 5° (a chord's turn is
    // √(8 · tol / R): at tol 0.25 mm, 4.7°); with the sleeve at a quarter
    // (0.5 px) 39 chords turned up to 9.2° (now 76, 4.6°): the facets of
    // docs/screenshots/odomice-gui-remote.png.
    constexpr double r_m = 0.3, m_per_px = 0.002;
    PathDecimator path;
    for (int i = 0; i <= 900; ++i) {  // 1.8 m: 344°
      const double a = i * 0.002 / r_m;
      path.append(r_m * std::sin(a), r_m * (1.0 - std::cos(a)));
    }
    const PathDecimator::Level& level = path.level_for(m_per_px, PathDecimator::kDrawTolerancePx);
    SleeveSimplifier sleeve(level.tolerance_m * CachedCurve::kFineSleeveFraction);
    std::vector<double> x, y;
    double kx, ky;
    for (std::size_t i = 0; i < level.x_m.size(); ++i)
      if (sleeve.add(level.x_m[i], level.y_m[i], kx, ky)) x.push_back(kx), y.push_back(ky);
    if (sleeve.pending(kx, ky)) x.push_back(kx), y.push_back(ky);
    QVERIFY(x.size() > 10);
    double worst_deg = 0.0;
    for (std::size_t i = 1; i + 1 < x.size(); ++i) {
      const double a0 = std::atan2(y[i] - y[i - 1], x[i] - x[i - 1]), a1 = std::atan2(y[i + 1] - y[i], x[i + 1] - x[i]);
      worst_deg = std::max(worst_deg, std::abs(std::remainder(a1 - a0, 2 * std::numbers::pi)) * 180 / std::numbers::pi);
    }
    QVERIFY2(worst_deg <= 5.0, qPrintable(QStringLiteral("a vertex turns %1 deg (%2 points for %3 of the level)")
                                              .arg(worst_deg).arg(x.size()).arg(level.x_m.size())));
  }

  void history_truncate_equals_a_shorter_run() {
    // TrackHistory cut back to n steps (and r resets) equals a history that
    // only ever got those steps — path, tracks, outlier marks — with or
    // without pose resets on either side of the cut.
    for (const long reset_at : {-1L, 300L, 900L}) {
      for (const std::size_t n : {std::size_t(250), std::size_t(600), std::size_t(1000)}) {
        TrackHistory full, part;
        full.reset(four_mice());
        part.reset(four_mice());
        full.append(circle_steps(0, 1200, reset_at));
        const bool reset_kept = reset_at >= 0 && std::size_t(reset_at) < n;
        part.append(circle_steps(0, n, reset_kept ? reset_at : -1));
        full.truncate(n, reset_kept ? 1 : 0);
        QString why;
        QVERIFY2(same_history(full, part, why),
                 qPrintable(QStringLiteral("reset %1, n %2: %3").arg(reset_at).arg(n).arg(why)));
        // And the same steps again give the same history as the whole run.
        TrackHistory again;
        again.reset(four_mice());
        again.append(circle_steps(0, 1200, reset_at >= 0 && !reset_kept ? -1 : reset_at));
        full.append(circle_steps(n, 1200, reset_at >= 0 && !reset_kept ? -1 : reset_at));
        QVERIFY2(same_history(full, again, why), qPrintable(QStringLiteral("resumed, n %1: %2").arg(n).arg(why)));
      }
    }
  }

  void every_outlier_step_is_marked() {
    // The marks are one per outlier step and mouse (the status light shows
    // each step; one mark per episode hid most of them).
    TrackHistory h;
    h.reset(four_mice());
    h.append(circle_steps(0, 700));
    std::size_t expected = 1;  // mouse 0 at step 100
    for (std::size_t s = 0; s < 700; ++s) expected += s % 7 < 3;
    QCOMPARE(h.outliers().size(), expected);
    for (const auto& m : h.outliers()) {
      QVERIFY(m.mouse == 2 || (m.mouse == 0 && m.step == 100));
      QCOMPARE(m.t_s, h.t_s()[m.step]);
    }
  }

  void frame_log_gives_back_every_frame() {
    // Packed frames, escapes (counts beyond 16 bits, device 300, a 2-hour
    // gap) and more than one 65 536-frame chunk: at(i) is the frame appended.
    std::vector<odomice::Frame> frames;
    std::mt19937 rng(11);
    std::int64_t t = 1'000'000;
    for (int i = 0; i < 200000; ++i) {
      odomice::Frame f;
      t += 1 + std::int64_t(rng() % 1000);
      if (i == 70000) t += std::int64_t(2) * 3600 * 1'000'000;
      f.t_us = t;
      f.device = odomice::DeviceIndex(i == 5 ? 300 : rng() % 4);
      f.kind = i % 1000 == 0 ? odomice::FrameKind::dropped : odomice::FrameKind::motion;
      f.dx = int(rng() % 200) - 100;
      f.dy = i == 9 ? 32767 * 3 : (i == 10 ? -40000 : int(rng() % 50) - 25);
      frames.push_back(f);
    }
    FrameLog log;
    for (const auto& f : frames) log.append(f);
    QCOMPARE(log.size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i)
      if (!(log.at(i) == frames[i])) QFAIL(qPrintable(QStringLiteral("frame %1 differs").arg(i)));
    // 12 B per frame in whole chunks of 65 536 (4 here: 3.1 MB). The 2-hour
    // gap escapes the rest of its chunk (offsets are 32-bit µs from the
    // chunk's first frame): < 65 536 whole frames of 24 B (1.6 MB) more.
    QVERIFY2(log.bytes() <= 4 * 65536 * 12 + 65536 * 24 + 4096, qPrintable(QString::number(log.bytes())));
  }

  // "no data" (issue 16): 0.5 s after a mouse's last report on the stream
  // clock, counted from the run's first frame for one that never reported.
  void mouse_without_reports_has_no_data() {
    MouseActivity a;
    a.reset(2);
    StepBatch b(2);
    QCOMPARE(a.silent_for_s(0, 5'000'000), 0.0);  // no frame yet: no clock to judge by
    b.reset(2);
    b.first_us = 1'000'000;
    b.stream_us = 1'010'000;
    b.frames_total = 1;
    b.frames[0] = 1;
    a.add(b);
    QCOMPARE(a.silent_for_s(0, 1'400'000), 0.39);
    QVERIFY(!a.no_data(0, 1'510'000));
    QVERIFY(a.no_data(0, 1'511'000));
    QVERIFY(!a.no_data(1, 1'500'000));  // never reported: from the first frame, 0.5 s
    QVERIFY(a.no_data(1, 1'501'000));
  }

  void mouse_moving_alone_is_flagged() {
    MouseActivity a;
    a.reset(3);
    StepBatch b(3);
    // 0.6 s of 10 ms batches: mouse 1 reports 8 frames per 40 ms (200 Hz)
    // with counts, the others nothing.
    for (int i = 1; i <= 60; ++i) {
      b.reset(3);
      b.stream_us = 1'000'000 + i * 10'000;
      b.frames_total = 1;
      b.frames[1] = (i % 4 == 0) ? 5 : 1;
      b.abs_counts[1] = 10;
      a.add(b);
    }
    QVERIFY(a.moving_alone(1));
    QVERIFY(!a.moving_alone(0));
    QVERIFY(!a.moving_alone(2));
    QVERIFY2(std::abs(a.rate_hz(1) - 200.0) < 20.0, qPrintable(QString::number(a.rate_hz(1))));
    // Now the others move as much: nobody is alone.
    for (int i = 61; i <= 120; ++i) {
      b.reset(3);
      b.stream_us = 1'000'000 + i * 10'000;
      b.frames_total = 3;
      b.abs_counts = {10, 10, 10};
      a.add(b);
    }
    QVERIFY(!a.moving_alone(1));
  }
};

QTEST_GUILESS_MAIN(TestPathDecimator)
#include "tst_path_decimator.moc"
