// SPDX-License-Identifier: MIT
// The estimator against mice that fail the way real mice fail, on frames
// generated analytically (synthetic_mice.hpp): lift-off left out within two
// report periods, slow motion not mistaken for it, a sensor past its speed
// limit left out (saturated), a noisy mouse left out (noisy) while a biased
// one stays an outlier, and the pose coasting on the last twist when no
// mouse can be trusted (docs/design.md#mouse-health).
#include <QTest>

#include <cmath>
#include <random>
#include <vector>

#include "odomice/estimator.hpp"
#include "synthetic_mice.hpp"

using namespace odomice;
using namespace odomice::test;

namespace {

// The three mice of the paper plus a fourth at 1 kHz on the other side, so
// every mouse has at least two others to be judged against.
std::vector<SynthMouse> four_mice() {
  auto v = three_mice();
  SynthMouse m;
  m.model.theta_rad = 0.5;
  m.model.position_m = {0.11, 0.14};
  m.model.counts_per_m = {62000.0, 61000.0};
  m.poll_hz = 1000;
  m.phase = 0.25;
  v.push_back(m);
  return v;
}

// First step at or after t_s whose health of `mouse` is not ok.
double first_excluded_s(const std::vector<Step>& steps, std::size_t mouse, double t_s) {
  for (const Step& st : steps)
    if (st.t_s >= t_s && excluded(st.health[mouse])) return st.t_s;
  return 1e9;
}

}  // namespace

class TestMouseFailures : public QObject {
  Q_OBJECT
 private slots:
  void lift_off_is_left_out_within_two_periods_data() {
    QTest::addColumn<int>("mouse");
    QTest::newRow("125 Hz mouse") << 0;
    QTest::newRow("500 Hz mouse") << 1;
    QTest::newRow("1 kHz mouse") << 2;
  }
  void lift_off_is_left_out_within_two_periods() {
    QFETCH(int, mouse);
    const auto mice = four_mice();
    const auto lifted = static_cast<std::size_t>(mouse);
    const std::int64_t t_lift = kStartUs + 1'234'000, t_land = t_lift + 300'000;
    const Synth s = synthesize(mice, StepTwist{0.25, 0.0, 0.4}, 3.0, [&](std::size_t i, std::int64_t t) {
      return i != lifted || t < t_lift || t >= t_land;
    });
    const Tracked r = track(mice, s.frames, EstimatorOptions{});
    // Its last report before the lift: no counts from there on. The step
    // that holds 2 report periods of silence (kLiftCounts are ~4 counts of
    // ~100 per period at 0.25 m/s) is the first left out: within 2 periods
    // plus one 10 ms step of the lift.
    const double period_s = 1.0 / mice[lifted].poll_hz;
    const double latency_s = first_excluded_s(r.steps, lifted, t_lift * 1e-6) - t_lift * 1e-6;
    qInfo("lifted mouse %d (%.0f Hz): left out %.1f ms after the lift", mouse + 1, mice[lifted].poll_hz,
          latency_s * 1e3);
    QVERIFY2(latency_s <= 2 * period_s + 0.010 + 1e-6, qPrintable(QString::number(latency_s * 1e3)));
    std::size_t silent_steps = 0;
    for (const Step& st : r.steps) {
      const double t = st.t_s;
      if (t < t_lift * 1e-6) QCOMPARE(st.health[lifted], MouseHealth::ok);


      if (t > t_lift * 1e-6 + 2 * period_s + 0.010 && t < t_land * 1e-6 - period_s) {
        QVERIFY2(st.health[lifted] == MouseHealth::silent,
                 qPrintable(QStringLiteral("%1 at %2 s").arg(QString::fromUtf8(to_string(st.health[lifted]))).arg(t)));
        QCOMPARE(st.active[lifted], std::uint8_t{0});
        ++silent_steps;
      }
      // Back to ok after landing (its first report counts, the lost motion
      // is not spread back over the gap), and the others never left out.
      if (t > t_land * 1e-6 + 2 * period_s + 0.010 && t < s.t_end_us * 1e-6 - kIdleS)
        QCOMPARE(st.health[lifted], MouseHealth::ok);
      for (std::size_t i = 0; i < mice.size(); ++i)
        if (i != lifted) QCOMPARE(st.health[i], MouseHealth::ok);
    }
    QVERIFY(silent_steps > 25);
    // The lost 75 mm of its motion cost nothing: quantisation level (the
    // lift's own partial step leaks below the outlier threshold once).
    const double err = position_error(r.pose, s.truth);
    QVERIFY2(err < 0.3e-3, qPrintable(QStringLiteral("%1 um").arg(err * 1e6)));
  }

  void slow_or_sudden_motion_is_not_a_failure_data() {
    QTest::addColumn<double>("vx");
    QTest::addColumn<double>("omega");
    // 2 mm/s: a 125 Hz mouse reports about every 8th poll; a spin about a
    // point near no mouse; a sudden 0.6 m/s start (from rest in one poll).
    QTest::newRow("creeping 2 mm/s") << 0.002 << 0.0;
    QTest::newRow("slow spin") << 0.0 << 0.05;
    QTest::newRow("sudden 0.6 m/s") << 0.6 << 0.0;
    QTest::newRow("sudden arc") << 0.4 << 1.5;
  }
  void slow_or_sudden_motion_is_not_a_failure() {
    QFETCH(double, vx);
    QFETCH(double, omega);
    auto mice = four_mice();
    for (auto& m : mice) m.model.max_speed_mps = 1.5;
    const Synth s = synthesize(mice, StepTwist{vx, 0.0, omega}, 4.0);
    const Tracked r = track(mice, s.frames, EstimatorOptions{});
    for (const Step& st : r.steps)
      for (std::size_t i = 0; i < mice.size(); ++i) {
        // Outliers may happen at the velocity jumps; no mouse is ever taken
        // for lifted, saturated or noisy.
        QVERIFY2(st.health[i] == MouseHealth::ok || st.health[i] == MouseHealth::outlier,
                 qPrintable(QStringLiteral("mouse %1 %2 at %3 s").arg(i + 1).arg(QString::fromUtf8(to_string(st.health[i]))).arg(st.t_s)));
        QVERIFY(!st.coasted);
      }
    const double travelled = std::hypot(vx, omega * 0.2) * 4.0;
    QVERIFY2(position_error(r.pose, s.truth) < 1e-4 + 1e-3 * travelled,
             qPrintable(QString::number(position_error(r.pose, s.truth) * 1e3)));
  }

  void saturated_mouse_is_left_out() {
    auto mice = four_mice();
    for (auto& m : mice) m.model.max_speed_mps = 3.0;
    mice[1].model.max_speed_mps = 0.25;  // a slow sensor: 0.9 × 0.25 < 0.3 m/s
    const Synth s = synthesize(mice, StepTwist{0.3, 0.0, 0.0}, 2.0);
    const Tracked r = track(mice, s.frames, EstimatorOptions{});
    std::size_t saturated = 0, moving = 0;
    for (const Step& st : r.steps) {
      if (st.sensor_speed_mps[1] < 0.29) continue;  // starting and stopping steps
      ++moving;
      QCOMPARE(st.health[1], MouseHealth::saturated);
      QCOMPARE(st.active[1], std::uint8_t{0});
      QCOMPARE(st.fitted_mice, std::size_t{3});
      QCOMPARE(st.health[0], MouseHealth::ok);
      QVERIFY(std::abs(st.sensor_speed_mps[0] - 0.3) < 0.01);
      saturated += st.health[1] == MouseHealth::saturated;
    }
    QVERIFY(moving > 150);
    QCOMPARE(saturated, moving);
    // --max-sensor-speed overrides the calibration's limits.
    EstimatorOptions o;
    o.max_sensor_speed_mps = 1.0;
    for (const Step& st : track(mice, s.frames, o).steps) QVERIFY(st.health[1] != MouseHealth::saturated);
  }

  void every_mouse_saturated_keeps_them_then_coasts() {
    auto mice = four_mice();
    for (auto& m : mice) m.model.max_speed_mps = 0.25;
    // All four past their limit; from 1.5 s to 1.8 s they lose track (send
    // nothing). Reporting, they are all the robot has: kept, flagged. Silent,
    // the robot cannot have stopped within a step from 0.3 m/s: coasted.
    const std::int64_t t_loss = kStartUs + 1'500'000, t_back = t_loss + 300'000;
    const Synth s = synthesize(mice, StepTwist{0.3, 0.0, 0.2}, 3.0, [&](std::size_t, std::int64_t t) {
      return t < t_loss || t >= t_back;
    });
    const Tracked r = track(mice, s.frames, EstimatorOptions{});
    std::size_t coasted = 0;
    for (const Step& st : r.steps) {
      const bool lost = st.t_s > t_loss * 1e-6 + 0.02 && st.t_s < t_back * 1e-6;
      if (lost) {
        QVERIFY2(st.coasted, qPrintable(QString::number(st.t_s)));
        for (std::size_t i = 0; i < mice.size(); ++i) QCOMPARE(st.health[i], MouseHealth::saturated);
        // The last fitted twist goes on: 0.3 m/s.
        QVERIFY(std::abs(st.twist.vx_m / st.duration_s - 0.3) < 0.01);
      }
      coasted += st.coasted;
      if (!lost && st.sensor_speed_mps[0] > 0.25) QCOMPARE(st.health[0], MouseHealth::saturated);
    }
    QVERIFY(coasted >= 25 && coasted <= 32);
    // Constant motion: coasting is nearly exact where a stop would lose 90 mm.
    const double err = position_error(r.pose, s.truth);
    QVERIFY2(err < 2e-3, qPrintable(QStringLiteral("%1 mm").arg(err * 1e3)));
  }

  void coasting_ends_after_kCoastS() {
    auto mice = four_mice();
    for (auto& m : mice) m.model.max_speed_mps = 0.25;
    const std::int64_t t_loss = kStartUs + 1'500'000, t_back = t_loss + 1'500'000;
    const Synth s = synthesize(mice, StepTwist{0.3, 0.0, 0.0}, 4.0, [&](std::size_t, std::int64_t t) {
      return t < t_loss || t >= t_back;
    });
    const Tracked r = track(mice, s.frames, EstimatorOptions{});
    bool stopped = false;
    for (const Step& st : r.steps) {
      const double since = st.t_s - t_loss * 1e-6;
      if (since > kCoastS + 0.03 && st.t_s < t_back * 1e-6) {
        QCOMPARE(st.twist.vx_m, 0.0);  // bounded: no endless guess
        QVERIFY(st.coasted);
        stopped = true;
      }
    }
    QVERIFY(stopped);
  }

  void noisy_mouse_is_left_out_biased_one_is_an_outlier_data() {
    QTest::addColumn<bool>("biased");
    QTest::newRow("noisy (wrong height)") << false;
    QTest::newRow("biased (8 % scale)") << true;
  }
  void noisy_mouse_is_left_out_biased_one_is_an_outlier() {
    QFETCH(bool, biased);
    auto mice = four_mice();
    if (biased) mice[3].scale = 1.08;
    Synth s = synthesize(mice, StepTwist{0.2, 0.0, 0.3}, 4.0);
    if (!biased) {
      // Zero-mean noise of σ = 6 counts on each of mouse 4's reports (1 kHz):
      // ~19 counts (0.3 mm) per 10 ms step, against ~1 count for the others.
      std::mt19937_64 rng(11);
      std::normal_distribution<double> noise(0.0, 6.0);
      for (Frame& f : s.frames)
        if (f.device == 3) {
          f.dx += static_cast<std::int32_t>(std::lround(noise(rng)));
          f.dy += static_cast<std::int32_t>(std::lround(noise(rng)));
        }
    }
    const Tracked r = track(mice, s.frames, EstimatorOptions{});
    std::size_t judged = 0, noisy = 0, outlier = 0;
    for (const Step& st : r.steps) {
      for (std::size_t i = 0; i < 3; ++i)
        QVERIFY2(st.health[i] == MouseHealth::ok || st.health[i] == MouseHealth::outlier,
                 qPrintable(QStringLiteral("mouse %1 %2 at %3 s").arg(i + 1).arg(QString::fromUtf8(to_string(st.health[i]))).arg(st.t_s)));
      // After 0.8 s of motion (the median needs half of its 1 s window) until the stop.
      if (st.t_s < kStartUs * 1e-6 + kIdleS + 0.8 || st.t_s > s.t_end_us * 1e-6 - kIdleS) continue;
      ++judged;
      noisy += st.health[3] == MouseHealth::noisy;
      outlier += st.health[3] == MouseHealth::outlier;
      QVERIFY(excluded(st.health[3]));
    }
    qInfo("%s: noisy in %zu, outlier in %zu of %zu steps", biased ? "biased" : "noisy", noisy, outlier, judged);
    QVERIFY(judged > 300);
    if (biased) {
      QCOMPARE(noisy, std::size_t{0});
    } else {
      QVERIFY(noisy >= judged * 9 / 10);
    }
  }
};

QTEST_APPLESS_MAIN(TestMouseFailures)
#include "tst_mouse_failures.moc"
