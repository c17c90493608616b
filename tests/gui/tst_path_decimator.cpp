// PathDecimator (what the path view draws) and MouseActivity (which row
// lights up): numbers against constructed paths and activity.
#include <QTest>

#include <cmath>
#include <numbers>

#include "mouse_activity.hpp"
#include "path_decimator.hpp"

using namespace odomice::ui;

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
