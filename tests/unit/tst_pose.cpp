// SPDX-License-Identifier: MIT
// Unit tests of the SE(2) step integration and angle wrapping.
#include <QTest>

#include <cmath>
#include <numbers>

#include "odomice/pose.hpp"

using namespace odomice;

class TestPose : public QObject {
  Q_OBJECT
 private slots:
  void straight_line() {
    const Pose2 p = integrate_se2(Pose2{1.0, 2.0, std::numbers::pi / 2}, StepTwist{0.5, 0.0, 0.0});
    QVERIFY(std::abs(p.x_m - 1.0) < 1e-12);
    QVERIFY(std::abs(p.y_m - 2.5) < 1e-12);
  }
  void quarter_circle_arc() {
    // Driving a quarter circle of radius r: arc length r·π/2, rotation π/2;
    // ends at (r, r) with heading π/2, exactly, in one step.
    const double r = 0.3;
    const Pose2 p = integrate_se2(Pose2{}, StepTwist{r * std::numbers::pi / 2, 0.0, std::numbers::pi / 2});
    QVERIFY2(std::abs(p.x_m - r) < 1e-12, qPrintable(QString::number(p.x_m)));
    QVERIFY(std::abs(p.y_m - r) < 1e-12);
    QVERIFY(std::abs(p.phi_rad - std::numbers::pi / 2) < 1e-12);
  }
  void small_rotation_matches_many_substeps() {
    // The series branch (|Ω| < 1e-6) must agree with composing many tiny steps.
    const StepTwist t{0.01, 0.002, 5e-7};
    const Pose2 one = integrate_se2(Pose2{0, 0, 0.3}, t);
    Pose2 many{0, 0, 0.3};
    for (int i = 0; i < 1000; ++i)
      many = integrate_se2(many, StepTwist{t.vx_m / 1000, t.vy_m / 1000, t.omega_rad / 1000});
    QVERIFY(std::abs(one.x_m - many.x_m) < 1e-13);
    QVERIFY(std::abs(one.y_m - many.y_m) < 1e-13);
  }
  void wrap() {
    QCOMPARE(wrap_angle(3 * std::numbers::pi), std::numbers::pi);
    QVERIFY(std::abs(wrap_angle(-std::numbers::pi) - std::numbers::pi) < 1e-15);
    QVERIFY(std::abs(wrap_angle(0.1 + 4 * std::numbers::pi) - 0.1) < 1e-12);
  }
};

QTEST_GUILESS_MAIN(TestPose)
#include "tst_pose.moc"
