// SPDX-License-Identifier: MIT
// End-to-end accuracy of the estimator against the simulator's truth
// (docs/design.md#estimation, docs/design.md#testing): noise-free arcs, a
// faulty mouse among four, and the paper's square experiment over several
// seeds (its Table 2).
#include <QTest>

#include <array>

#include <cmath>
#include <numeric>
#include <vector>

#include "all_frames.hpp"
#include "odomice/estimator.hpp"
#include "odomice/simulator.hpp"

using namespace odomice;

namespace {

struct Run {
  double error_m = 0.0;       // final position error against the truth
  double heading_err_rad = 0.0;
  std::size_t moving_steps = 0;
  std::vector<std::size_t> outlier_steps;  // per mouse, among the moving steps
  // Per mouse, among the moving steps: how often it was left out for any
  // reason (outlier, silent, saturated, noisy, ...), and as a text for qInfo.
  std::vector<std::size_t> excluded_steps;
  std::vector<std::array<std::size_t, 8>> health_steps;
  std::size_t steps = 0;
  std::size_t coasted_steps = 0;

  QByteArray health_summary() const {
    QByteArray out;
    for (std::size_t i = 0; i < health_steps.size(); ++i) {
      out += "mouse " + QByteArray::number(qulonglong(i + 1)) + ":";
      for (std::size_t h = 1; h < health_steps[i].size(); ++h)
        if (health_steps[i][h])
          out += QByteArray(" ") + to_string(MouseHealth(h)) + " " + QByteArray::number(qulonglong(health_steps[i][h]));
      out += "; ";
    }
    return out + "coasted " + QByteArray::number(qulonglong(coasted_steps));
  }
};

// All of a simulator's frames, generated once (deterministic per seed).
using Recording = odomice::test::AllFrames;

Recording simulate(const SimulatedRobot& robot, const SimulationOptions& sim) {
  return odomice::test::simulate_all(robot, sim);
}

Run track(const Recording& rec, const SimulatedRobot& robot, const EstimatorOptions& options,
          std::vector<int> device_to_mouse = {}) {
  std::vector<MouseModel> mice;
  for (const auto& m : robot.mice) mice.push_back(m.truth);  // a perfect calibration
  if (device_to_mouse.empty()) {
    device_to_mouse.resize(rec.devices.size());
    std::iota(device_to_mouse.begin(), device_to_mouse.end(), 0);
  }
  Estimator est(mice, device_to_mouse, options);
  Run run;
  run.outlier_steps.assign(mice.size(), 0);
  run.excluded_steps.assign(mice.size(), 0);
  run.health_steps.assign(mice.size(), {});
  const StepCallback cb = [&](const Step& s) {
    ++run.steps;
    run.coasted_steps += s.coasted ? 1 : 0;
    if (std::hypot(s.twist.vx_m, s.twist.vy_m) > 1e-4 * options.period_s / 0.01 ||
        std::abs(s.twist.omega_rad) > 1e-3 * options.period_s / 0.01) {
      ++run.moving_steps;
      for (std::size_t i = 0; i < mice.size(); ++i) {
        run.outlier_steps[i] += s.outlier[i];
        run.excluded_steps[i] += excluded(s.health[i]) ? 1 : 0;
        ++run.health_steps[i][std::min<std::size_t>(7, static_cast<std::size_t>(s.health[i]))];
      }
    }
  };
  for (const Frame& f : rec.frames) est.push(f, cb);
  est.finish(cb);
  const Pose2 p = est.pose(), t = rec.truth.back().pose;
  run.error_m = std::hypot(p.x_m - t.x_m, p.y_m - t.y_m);
  run.heading_err_rad = std::abs(wrap_angle(p.phi_rad - t.phi_rad));
  return run;
}

SimulatedRobot load_robot(const char* name) { return test::load_mice_resource(name); }

}  // namespace

class TestTrackingAccuracy : public QObject {
  Q_OBJECT
 private slots:
  void ideal_arcs_data() {
    QTest::addColumn<double>("period_ms");
    QTest::newRow("1 ms") << 1.0;
    QTest::newRow("8 ms") << 8.0;
    QTest::newRow("10 ms") << 10.0;
    QTest::newRow("100 ms") << 100.0;
  }
  void ideal_arcs() {
    QFETCH(double, period_ms);
    const SimulatedRobot robot = load_robot("three-ideal-125hz.json");
    SimulationOptions sim;
    sim.scenario = Scenario::arcs;
    sim.noise = false;
    const Recording rec = simulate(robot, sim);
    double path = 0.0;
    for (std::size_t i = 1; i < rec.truth.size(); ++i)
      path += std::hypot(rec.truth[i].pose.x_m - rec.truth[i - 1].pose.x_m,
                         rec.truth[i].pose.y_m - rec.truth[i - 1].pose.y_m);
    EstimatorOptions o;
    o.period_s = period_ms * 1e-3;
    const Run twist = track(rec, robot, o);
    o.method = Method::paper;
    const Run paper = track(rec, robot, o);
    o.reject_outliers = false;
    const Run paper_all = track(rec, robot, o);
    qInfo("arcs %.2f m, period %g ms: twist %.3f mm (%.4f deg), paper %.3f mm, paper w/o outliers %.3f mm",
          path, period_ms, twist.error_m * 1e3, twist.heading_err_rad * 57.3, paper.error_m * 1e3,
          paper_all.error_m * 1e3);
    QVERIFY2(twist.error_m <= 1e-3, qPrintable(QString::number(twist.error_m * 1e3)));
    QVERIFY(paper.error_m > twist.error_m);
  }

  // One of four mice counts 20 % too much (four-one-faulty.json, mouse 3 at
  // 1 kHz). Leave-one-out must make the four-mouse track about as good as
  // tracking with the three good mice alone, and flag the bad one.
  void faulty_mouse_data() {
    QTest::addColumn<double>("period_ms");
    QTest::addColumn<double>("min_flag_fraction");
    // At 10 ms and more the bad mouse's 20 % disagreement (~0.4 mm per step at
    // 0.2 m/s) is far above the step threshold (~0.19 mm) when it moves fast;
    // at 1 ms it is ~2.5 counts, below quantisation, and only the 0.5 s
    // window test (20 % of ~0.1 m against 5 %) sees it. Either way the bad
    // mouse must be flagged in most moving steps.
    QTest::newRow("1 ms") << 1.0 << 0.5;
    QTest::newRow("10 ms") << 10.0 << 0.5;
    QTest::newRow("100 ms") << 100.0 << 0.5;
  }
  void faulty_mouse() {
    QFETCH(double, period_ms);
    QFETCH(double, min_flag_fraction);
    const SimulatedRobot robot = load_robot("four-one-faulty.json");
    constexpr std::size_t bad = 2;
    QCOMPARE(robot.mice[bad].scale_error, 1.2);
    SimulationOptions sim;
    sim.scenario = Scenario::arcs;
    sim.seed = 7;
    const Recording rec = simulate(robot, sim);
    EstimatorOptions o;
    o.period_s = period_ms * 1e-3;
    const Run all4 = track(rec, robot, o);
    const Run good3 = track(rec, robot, o, {0, 1, -1, 3});
    o.reject_outliers = false;
    const Run no_rejection = track(rec, robot, o);
    const double flagged =
        double(all4.outlier_steps[bad]) / double(std::max<std::size_t>(1, all4.moving_steps));
    qInfo("period %g ms: 4 mice %.2f mm, 3 good mice %.2f mm, 4 mice without rejection %.2f mm; "
          "bad mouse flagged in %.0f %% of %zu moving steps (good ones: %zu %zu %zu)",
          period_ms, all4.error_m * 1e3, good3.error_m * 1e3, no_rejection.error_m * 1e3,
          100 * flagged, all4.moving_steps, all4.outlier_steps[0], all4.outlier_steps[1],
          all4.outlier_steps[3]);
    qInfo("  health: %s", all4.health_summary().constData());
    qInfo("  health without rejection: %s", no_rejection.health_summary().constData());
    // Within 2x of the good mice alone (+0.5 mm: both are ~1 mm-level noise
    // walks, and a ratio of two small noisy numbers needs an absolute floor).
    QVERIFY2(all4.error_m <= 2.0 * good3.error_m + 0.5e-3,
             qPrintable(QStringLiteral("4 mice %1 mm vs 3 good %2 mm")
                            .arg(all4.error_m * 1e3).arg(good3.error_m * 1e3)));
    QVERIFY2(flagged > min_flag_fraction, qPrintable(QString::number(flagged)));
    // The rejection must be what helps: without it the bad mouse drags the track.
    QVERIFY(no_rejection.error_m > all4.error_m);
    // Good mice are rarely flagged (false alarms < 2 % of moving steps).
    for (std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{3}})
      QVERIFY2(all4.outlier_steps[i] < all4.moving_steps / 50 + 1,
               qPrintable(QString::number(all4.outlier_steps[i])));
  }

  // The paper's experiment (§6.1, Table 2): a ~2 m square, turn-move, at
  // 0.05 m/s and 0.05 rad/s, three mice of Table 1 with count noise, over ten
  // seeds: mean d̄ and sample std-dev s_n of the final position error.
  void square_seeds_data() {
    QTest::addColumn<double>("period_ms");
    QTest::newRow("1 ms") << 1.0;
    QTest::newRow("10 ms") << 10.0;
    QTest::newRow("100 ms") << 100.0;
  }
  void square_seeds() {
    QFETCH(double, period_ms);
    SimulatedRobot robot = default_simulated_robot();
    robot.mice.resize(3);  // the paper's three mice
    std::vector<double> twist_err, paper_err;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      SimulationOptions sim;
      sim.scenario = Scenario::square;
      sim.seed = seed;
      const Recording rec = simulate(robot, sim);
      EstimatorOptions o;
      o.period_s = period_ms * 1e-3;
      twist_err.push_back(track(rec, robot, o).error_m);
      o.method = Method::paper;
      paper_err.push_back(track(rec, robot, o).error_m);
    }
    auto stats = [](const std::vector<double>& v) {
      const double mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
      double ss = 0.0;
      for (double x : v) ss += (x - mean) * (x - mean);
      return std::pair{mean, std::sqrt(ss / double(v.size() - 1))};
    };
    const auto [tm, ts] = stats(twist_err);
    const auto [pm, ps] = stats(paper_err);
    qInfo("square, 10 seeds, period %g ms: twist d=%.2f mm s_n=%.2f mm; paper d=%.2f mm s_n=%.2f mm",
          period_ms, tm * 1e3, ts * 1e3, pm * 1e3, ps * 1e3);
    // Twist no worse than paper: on the slow square at 100 ms both are
    // noise-limited (measured 1.70 vs 1.69 mm, seed by seed nearly equal),
    // so compare the paired differences against twice their standard error.
    std::vector<double> diff;
    for (std::size_t i = 0; i < twist_err.size(); ++i) diff.push_back(twist_err[i] - paper_err[i]);
    const auto [dm, ds] = stats(diff);
    QVERIFY2(dm <= 2.0 * ds / std::sqrt(double(diff.size())) || tm <= pm,
             qPrintable(QStringLiteral("twist %1 mm, paper %2 mm").arg(tm * 1e3).arg(pm * 1e3)));
    if (period_ms < 50) QVERIFY(tm <= pm);
    // Sane bound: the count noise alone (0.4–0.6 mm/√m per axis, 2 m of path)
    // puts each mouse ~1 mm off and the heading ~5 mrad off across a 0.3 m
    // baseline, i.e. a few mm at the end; 10 mm would mean a real defect.
    QVERIFY2(tm < 10e-3, qPrintable(QString::number(tm * 1e3)));
  }
};

QTEST_GUILESS_MAIN(TestTrackingAccuracy)
#include "tst_tracking_accuracy.moc"
