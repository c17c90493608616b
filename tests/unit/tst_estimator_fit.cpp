// SPDX-License-Identifier: MIT
// Unit tests of the two per-step fits: exact recovery of rigid motions,
// weights, degenerate input (docs/design.md#the-twist-fit).
#include <QTest>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "odomice/estimator.hpp"

using namespace odomice;

namespace {

// Points as columns, 2 rows fixed: Eigen::umeyama then works on a 2×2 SVD
// (a MatrixXd made it a dynamic JacobiSVD: 46 s of compile under ASan).
using PointSet = Eigen::Matrix<double, 2, Eigen::Dynamic>;

std::vector<Vec2> layout(int k) {
  // Sensors on a ring of 0.1–0.2 m around an off-centre point, like mice
  // under a robot (the robot origin need not be among them).
  std::vector<Vec2> m;
  for (int i = 0; i < k; ++i) {
    const double a = 2.0 * std::numbers::pi * i / k + 0.3;
    const double r = 0.1 + 0.1 * (i % 2);
    m.push_back(Vec2{0.03 + r * std::cos(a), -0.02 + r * std::sin(a)});
  }
  return m;
}

// d_i = V + Ω J m_i: what the mice measure over a step with twist (V, Ω).
std::vector<Vec2> displacements(const std::vector<Vec2>& m, const StepTwist& t) {
  std::vector<Vec2> d;
  for (const Vec2& p : m) d.push_back(Vec2{t.vx_m - t.omega_rad * p.y, t.vy_m + t.omega_rad * p.x});
  return d;
}

// The rigid transform P -> Q by Eigen's Umeyama (no scaling), the reference
// fit_point_pairs is checked against.
RigidTransform2 umeyama(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  const auto k = static_cast<Eigen::Index>(p.size());
  PointSet src(2, k), dst(2, k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const auto j = static_cast<std::size_t>(i);
    src.col(i) << p[j].x, p[j].y;
    dst.col(i) << q[j].x, q[j].y;
  }
  const Eigen::Matrix3d u = Eigen::umeyama(src, dst, false);
  return {std::atan2(u(1, 0), u(0, 0)), Vec2{u(0, 2), u(1, 2)}};
}

}  // namespace

class TestEstimatorFit : public QObject {
  Q_OBJECT
 private slots:
  void twist_exact_data() {
    QTest::addColumn<int>("k");
    QTest::addColumn<double>("vx");
    QTest::addColumn<double>("vy");
    QTest::addColumn<double>("omega");
    QTest::newRow("k=2 forward+turn") << 2 << 0.002 << 0.0 << 0.01;
    QTest::newRow("k=3 arc") << 3 << 0.0015 << -0.0003 << -0.02;
    QTest::newRow("k=4 lateral") << 4 << 0.0 << 0.004 << 0.0;
    QTest::newRow("k=8 spin") << 8 << 0.0 << 0.0 << 0.05;
    QTest::newRow("k=3 large step") << 3 << 0.05 << 0.02 << 0.7;
  }
  void twist_exact() {
    QFETCH(int, k);
    QFETCH(double, vx);
    QFETCH(double, vy);
    QFETCH(double, omega);
    const auto m = layout(k);
    const StepTwist truth{vx, vy, omega};
    const auto d = displacements(m, truth);
    const StepTwist t = fit_twist(m.data(), d.data(), nullptr, m.size());
    // Exact data: only rounding remains (values ~1e-2, double ~1e-16).
    QVERIFY2(std::abs(t.vx_m - vx) < 1e-15 && std::abs(t.vy_m - vy) < 1e-15,
             qPrintable(QStringLiteral("V (%1, %2)").arg(t.vx_m).arg(t.vy_m)));
    QVERIFY2(std::abs(t.omega_rad - omega) < 1e-14, qPrintable(QString::number(t.omega_rad)));
    // Positive weights do not change an exact fit.
    std::vector<double> w;
    for (int i = 0; i < k; ++i) w.push_back(1.0 + i);
    const StepTwist tw = fit_twist(m.data(), d.data(), w.data(), m.size());
    QVERIFY(std::abs(tw.omega_rad - omega) < 1e-14 && std::abs(tw.vx_m - vx) < 1e-15);
  }

  void twist_is_weighted_least_squares() {
    // Noisy data: the closed form must equal the 3x3 weighted normal
    // equations solved by Eigen, to rounding.
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, 1e-4);
    const auto m = layout(5);
    auto d = displacements(m, StepTwist{0.003, 0.001, 0.02});
    for (auto& v : d) v = Vec2{v.x + noise(rng), v.y + noise(rng)};
    const std::vector<double> w{1.0, 2.0, 0.5, 3.0, 1.5};
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < m.size(); ++i) {
      Eigen::Matrix<double, 2, 3> j;
      j << 1, 0, -m[i].y, 0, 1, m[i].x;
      a += w[i] * j.transpose() * j;
      b += w[i] * j.transpose() * Eigen::Vector2d(d[i].x, d[i].y);
    }
    const Eigen::Vector3d x = a.ldlt().solve(b);
    const StepTwist t = fit_twist(m.data(), d.data(), w.data(), m.size());
    QVERIFY2(std::abs(t.vx_m - x(0)) < 1e-15 && std::abs(t.vy_m - x(1)) < 1e-15 &&
                 std::abs(t.omega_rad - x(2)) < 1e-13,
             qPrintable(QStringLiteral("%1 %2 %3 vs %4 %5 %6")
                            .arg(t.vx_m).arg(t.vy_m).arg(t.omega_rad).arg(x(0)).arg(x(1)).arg(x(2))));
    // A zero weight removes a mouse: corrupt it and the fit stays exact.
    auto d2 = displacements(m, StepTwist{0.003, 0.001, 0.02});
    d2[2] = Vec2{0.5, -0.5};
    std::vector<double> w2{1, 1, 0, 1, 1};
    const StepTwist t2 = fit_twist(m.data(), d2.data(), w2.data(), m.size());
    QVERIFY(std::abs(t2.omega_rad - 0.02) < 1e-14 && std::abs(t2.vx_m - 0.003) < 1e-15);
    // ... and a large weight pulls the fit toward that mouse.
    w2[2] = 100.0;
    const StepTwist t3 = fit_twist(m.data(), d2.data(), w2.data(), m.size());
    QVERIFY(std::abs(t3.vx_m - 0.003) > 0.1);
  }

  void twist_degenerate() {
    const Vec2 m[3] = {{0.1, 0.1}, {0.1, 0.1}, {0.1, 0.1}};
    const Vec2 d[3] = {{0.001, 0.0}, {0.003, 0.0}, {0.002, 0.003}};
    // One position only: no rotation information, V = mean displacement.
    StepTwist t = fit_twist(m, d, nullptr, 3);
    QCOMPARE(t.omega_rad, 0.0);
    QVERIFY(std::abs(t.vx_m - 0.002) < 1e-15 && std::abs(t.vy_m - 0.001) < 1e-15);
    t = fit_twist(m, d, nullptr, 1);
    QCOMPARE(t.omega_rad, 0.0);
    QCOMPARE(t.vx_m, 0.001);
    t = fit_twist(m, d, nullptr, 0);
    QCOMPARE(t.vx_m, 0.0);
    const double zero_w[3] = {0, 0, 0};
    t = fit_twist(m, d, zero_w, 3);
    QVERIFY(t.vx_m == 0.0 && t.vy_m == 0.0 && t.omega_rad == 0.0);
  }

  void point_pairs_exact_data() {
    QTest::addColumn<int>("k");
    QTest::addColumn<double>("omega");
    QTest::newRow("k=2") << 2 << 0.01;
    QTest::newRow("k=3") << 3 << -0.4;
    QTest::newRow("k=4") << 4 << 2.9;    // beyond ±π/2: atan2, not arctan of a ratio
    QTest::newRow("k=8") << 8 << -3.0;
  }
  void point_pairs_exact() {
    QFETCH(int, k);
    QFETCH(double, omega);
    // Points far from the origin: the printed Eq. 5 (x_i − ȳ, y_i − x̄)
    // would fail here, the corrected one must not.
    auto p = layout(k);
    for (auto& v : p) v = Vec2{v.x + 1.3, v.y - 0.7};
    const Vec2 t{0.25, -0.125};
    const double c = std::cos(omega), s = std::sin(omega);
    std::vector<Vec2> q;
    for (const Vec2& v : p) q.push_back(Vec2{c * v.x - s * v.y + t.x, s * v.x + c * v.y + t.y});
    const RigidTransform2 r = fit_point_pairs(p.data(), q.data(), p.size());
    QVERIFY2(std::abs(r.omega_rad - omega) < 1e-13, qPrintable(QString::number(r.omega_rad)));
    QVERIFY(std::abs(r.t_m.x - t.x) < 1e-13 && std::abs(r.t_m.y - t.y) < 1e-13);
    // Same as Eigen's Umeyama (no scaling) on the same sets.
    const RigidTransform2 u = umeyama(p, q);
    QVERIFY(std::abs(u.omega_rad - r.omega_rad) < 1e-12);
    QVERIFY(std::abs(u.t_m.x - r.t_m.x) < 1e-12 && std::abs(u.t_m.y - r.t_m.y) < 1e-12);
  }
  void point_pairs_noisy_matches_umeyama() {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(0.0, 1e-3);
    auto p = layout(6);
    std::vector<Vec2> q;
    for (const Vec2& v : p) q.push_back(Vec2{v.x + 0.01 + noise(rng), v.y + noise(rng)});
    const RigidTransform2 r = fit_point_pairs(p.data(), q.data(), p.size());
    const RigidTransform2 u = umeyama(p, q);
    QVERIFY(std::abs(u.omega_rad - r.omega_rad) < 1e-12);
    QVERIFY(std::abs(u.t_m.x - r.t_m.x) < 1e-12 && std::abs(u.t_m.y - r.t_m.y) < 1e-12);
  }
  void point_pairs_degenerate() {
    const Vec2 p{0.1, 0.2}, q{0.13, 0.16};
    const RigidTransform2 one = fit_point_pairs(&p, &q, 1);
    QCOMPARE(one.omega_rad, 0.0);
    QVERIFY(std::abs(one.t_m.x - 0.03) < 1e-15 && std::abs(one.t_m.y + 0.04) < 1e-15);
    const RigidTransform2 none = fit_point_pairs(&p, &q, 0);
    QVERIFY(none.omega_rad == 0.0 && none.t_m.x == 0.0 && none.t_m.y == 0.0);
  }
  void names() {
    QCOMPARE(QString::fromLatin1(to_string(Method::paper)), QStringLiteral("paper"));
    QCOMPARE(QString::fromLatin1(to_string(MouseHealth::silent)), QStringLiteral("silent"));
  }
};

QTEST_GUILESS_MAIN(TestEstimatorFit)
#include "tst_estimator_fit.moc"
