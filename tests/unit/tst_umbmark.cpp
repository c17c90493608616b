// SPDX-License-Identifier: MIT
// UMBmark (Borenstein): per-run end errors, centres of gravity and
// E_max,syst against hand-computed numbers, against the simulator's truth
// (a known systematic scale error predicts the end of each square exactly),
// and kept in the calibration JSON across a rewrite.
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

#include "odomice/calibration_file.hpp"
#include "odomice/simulator.hpp"
#include "odomice/umbmark.hpp"

using namespace odomice;

namespace {

constexpr double kPi = std::numbers::pi;

// Where odometry believes a UMBmark square ends when every distance it sees
// is `scale` × the true one and every turn is `scale` × the true turn: side,
// turn, four times (Borenstein drives a side first, then turns).
Vec2 predicted_end(double side_m, double scale, bool cw) {
  Pose2 p;
  const double turn = (cw ? -1.0 : 1.0) * kPi / 2 * scale;
  for (int i = 0; i < 4; ++i) {
    p = integrate_se2(p, StepTwist{side_m * scale, 0.0, 0.0});
    p = integrate_se2(p, StepTwist{0.0, 0.0, turn});
  }
  return {p.x_m, p.y_m};
}

// A noise-free simulated square; returns the run as odometry with
// `calibration` sees it and as the truth measures it.
UmbmarkRun simulated_run(const SimulatedRobot& robot, const Calibration& calibration, bool cw) {
  SimulationOptions o;
  o.scenario = cw ? Scenario::umbmark_cw : Scenario::umbmark_ccw;
  o.noise = false;
  auto source = make_simulator(robot, o);
  auto end = track_end_pose(*source, calibration);
  if (!end) qFatal("%s", end.error().message.c_str());
  const Pose2 truth = source->truth().back().pose;
  return UmbmarkRun{cw ? UmbmarkDirection::cw : UmbmarkDirection::ccw, {end->x_m, end->y_m},
                    {truth.x_m, truth.y_m}};
}

}  // namespace

class TestUmbmark : public QObject {
  Q_OBJECT
 private slots:
  // Two cw runs, one ccw run, errors worked out by hand:
  //   cw 1: (0.010, −0.020) − (0.002, 0.001) = (0.008, −0.021)
  //   cw 2: (0.012, −0.018) − (0, 0)         = (0.012, −0.018)
  //   cg_cw = (0.010, −0.0195), r = √(0.0001 + 0.00038025) = 0.0219146070…
  //   ccw:  (−0.004, 0.015) − (0.001, 0.003) = (−0.005, 0.012), r = 0.013
  //   E_max,syst = 0.0219146070…
  // Only rounding separates the code from these (1e-15 m).
  void hand_computed() {
    const std::vector<UmbmarkRun> runs{
        {UmbmarkDirection::cw, {0.010, -0.020}, {0.002, 0.001}},
        {UmbmarkDirection::cw, {0.012, -0.018}, {0.0, 0.0}},
        {UmbmarkDirection::ccw, {-0.004, 0.015}, {0.001, 0.003}},
    };
    auto r = evaluate_umbmark(runs, 0.5);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
    QCOMPARE(r->error_m.size(), std::size_t(3));
    QVERIFY(std::abs(r->error_m[0].x - 0.008) < 1e-15 && std::abs(r->error_m[0].y + 0.021) < 1e-15);
    QVERIFY(std::abs(r->cg_cw_m.x - 0.010) < 1e-15 && std::abs(r->cg_cw_m.y + 0.0195) < 1e-15);
    QVERIFY(std::abs(r->cg_ccw_m.x + 0.005) < 1e-15 && std::abs(r->cg_ccw_m.y - 0.012) < 1e-15);
    QVERIFY2(std::abs(r->r_cg_cw_m - 0.021914607000811125) < 1e-15, qPrintable(QString::number(r->r_cg_cw_m, 'g', 17)));
    QVERIFY(std::abs(r->r_cg_ccw_m - 0.013) < 1e-15);
    QCOMPARE(r->e_max_syst_m, r->r_cg_cw_m);
  }

  void needs_both_directions_and_finite_numbers() {
    auto only_cw = evaluate_umbmark({{UmbmarkDirection::cw, {0, 0}, {0, 0}}});
    QVERIFY(!only_cw.ok());
    QCOMPARE(only_cw.error().code, Errc::invalid_argument);
    QVERIFY2(only_cw.error().message.find("counter-clockwise") != std::string::npos, only_cw.error().message.c_str());
    auto nan = evaluate_umbmark({{UmbmarkDirection::cw, {NAN, 0}, {0, 0}}, {UmbmarkDirection::ccw, {0, 0}, {0, 0}}});
    QVERIFY(!nan.ok());
    QVERIFY2(nan.error().message.find("run 1") != std::string::npos, nan.error().message.c_str());
  }

  // With the true mice the odometry ends where the truth ends: noise-free,
  // the remaining error is quantisation and time alignment (the estimator's
  // noise-free arcs end 0.001–0.002 mm off over 2.55 m; a 2 m square with
  // four turns in place: allow 0.5 mm).
  void true_mice_have_no_systematic_error() {
    const SimulatedRobot robot = default_simulated_robot();
    const Calibration truth = calibration_of(robot);
    auto r = evaluate_umbmark({simulated_run(robot, truth, true), simulated_run(robot, truth, false)}, 0.5);
    QVERIFY(r.ok());
    QVERIFY2(r->e_max_syst_m < 0.5e-3, qPrintable(QString::number(r->e_max_syst_m)));
  }

  // A calibration whose every resolution is 2 % too high makes odometry see
  // every distance and every turn 1/1.02 times the truth (the twist fit is
  // linear in the displacements, positions unchanged). Each run's end error
  // is then predicted_end − truth end, and the simulator's truth must give
  // the same E_max,syst. Tolerance 0.5 mm as above (noise-free).
  void scale_error_matches_prediction() {
    const SimulatedRobot robot = default_simulated_robot();
    Calibration wrong = calibration_of(robot);
    for (MouseModel& m : wrong.mice) m.counts_per_m = {m.counts_per_m.x * 1.02, m.counts_per_m.y * 1.02};
    const UmbmarkRun cw = simulated_run(robot, wrong, true), ccw = simulated_run(robot, wrong, false);
    const Vec2 p_cw = predicted_end(0.5, 1 / 1.02, true), p_ccw = predicted_end(0.5, 1 / 1.02, false);
    QVERIFY2(std::hypot(cw.estimated_end_m.x - p_cw.x, cw.estimated_end_m.y - p_cw.y) < 0.5e-3,
             qPrintable(QStringLiteral("cw end (%1, %2), predicted (%3, %4)")
                            .arg(cw.estimated_end_m.x).arg(cw.estimated_end_m.y).arg(p_cw.x).arg(p_cw.y)));
    QVERIFY(std::hypot(ccw.estimated_end_m.x - p_ccw.x, ccw.estimated_end_m.y - p_ccw.y) < 0.5e-3);
    auto r = evaluate_umbmark({cw, ccw}, 0.5);
    QVERIFY(r.ok());
    // The truth ends at the start (a closed square), so r_cg ≈ |predicted end|.
    const double expected = std::max(std::hypot(p_cw.x, p_cw.y), std::hypot(p_ccw.x, p_ccw.y));
    QVERIFY2(expected > 0.02, qPrintable(QString::number(expected)));  // the error is far above the tolerance
    QVERIFY2(std::abs(r->e_max_syst_m - expected) < 0.5e-3,
             qPrintable(QStringLiteral("E_max,syst %1 m, predicted %2 m").arg(r->e_max_syst_m).arg(expected)));
  }

  // Saved under "umbmark", read back equal, other keys kept, rewrite-safe.
  void kept_in_the_calibration_file() {
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("cal.json")).toStdString();
    Calibration cal = calibration_of(default_simulated_robot());
    cal.surface = "workshop";
    auto parsed = parse_calibration(serialize_calibration(cal), "x");
    QVERIFY(parsed.ok());
    cal = *parsed;
    QVERIFY(umbmark_of(cal).ok() && !umbmark_of(cal)->has_value());
    auto r = evaluate_umbmark({{UmbmarkDirection::cw, {0.01, 0.02}, {0, 0}}, {UmbmarkDirection::ccw, {-0.03, 0.0}, {0, 0}}}, 0.5);
    QVERIFY(r.ok());
    r->checked = "2026-12-12T10:00:00Z";
    QVERIFY(save_calibration(with_umbmark(cal, *r), path).ok());
    auto loaded = load_calibration(path);
    QVERIFY(loaded.ok());
    QCOMPARE(loaded->surface, std::string("workshop"));
    auto back = umbmark_of(*loaded);
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().message.c_str());
    QVERIFY(back->has_value());
    QCOMPARE((*back)->runs.size(), std::size_t(2));
    QCOMPARE((*back)->e_max_syst_m, 0.03);
    QCOMPARE((*back)->checked, std::string("2026-12-12T10:00:00Z"));
    QCOMPARE((*back)->side_m, 0.5);
    // A rewrite of the calibration (e.g. a new surface name) keeps the check.
    Calibration renamed = *loaded;
    renamed.surface = "venue";
    auto again = parse_calibration(serialize_calibration(renamed), "y");
    QVERIFY(again.ok());
    QVERIFY(umbmark_of(*again)->has_value());
  }

  void malformed_key_names_the_field() {
    auto cal = parse_calibration(
        R"({"format":"odomice-calibration","version":1,"mice":[{"device":{},"theta_rad":0,"position_m":[0,0],)"
        R"("counts_per_m":[40000,40000]}],"umbmark":{"runs":[{"direction":"up"}]}})",
        "bad.json");
    QVERIFY(cal.ok());
    auto u = umbmark_of(*cal);
    QVERIFY(!u.ok());
    QCOMPARE(u.error().code, Errc::parse_error);
    QVERIFY2(u.error().message.find("umbmark.runs[0].direction") != std::string::npos, u.error().message.c_str());
  }
};

QTEST_GUILESS_MAIN(TestUmbmark)
#include "tst_umbmark.moc"
