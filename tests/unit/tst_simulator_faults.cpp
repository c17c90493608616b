// SPDX-License-Identifier: MIT
// The simulator's real failures (issue 17) against the truth they claim:
// lift-offs (fixed, random, the bumpy drive's seams), the tracking speed
// limit, wrong height, USB stalls and surface patches — each checked in the
// frames and in simulated_faults(), which must say exactly what the frames do.
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "all_frames.hpp"
#include "odomice/simulator.hpp"

using namespace odomice;

namespace {

std::string mice_file(const char* name) { return std::string(ODOMICE_RESOURCES_DIR) + "/mice/" + name; }

SimulatedRobot load_robot(const char* name) {
  auto robot = load_simulated_robot(mice_file(name));
  if (!robot) qFatal("%s", robot.error().message.c_str());
  return std::move(robot).value();
}

using Run = odomice::test::AllFrames;
Run run(const SimulatedRobot& robot, const SimulationOptions& o) { return odomice::test::simulate_all(robot, o); }

std::vector<FaultInterval> of_kind(const std::vector<FaultInterval>& all, std::size_t mouse, SimulatedFault kind) {
  std::vector<FaultInterval> out;
  for (const FaultInterval& f : all)
    if (f.mouse == mouse && f.kind == kind) out.push_back(f);
  return out;
}

bool inside_any(const std::vector<FaultInterval>& v, std::int64_t t_us) {
  return std::any_of(v.begin(), v.end(), [&](const FaultInterval& f) { return t_us >= f.begin_us && t_us < f.end_us; });
}

struct Sum {
  std::int64_t x = 0, y = 0;
  std::size_t frames = 0;
};

Sum sum_of(const Run& r, std::size_t mouse, std::int64_t from_us = INT64_MIN, std::int64_t to_us = INT64_MAX) {
  Sum s;
  for (const Frame& f : r.frames)
    if (f.device == mouse && f.t_us >= from_us && f.t_us < to_us) {
      s.x += f.dx;
      s.y += f.dy;
      ++s.frames;
    }
  return s;
}

// The counts of `r`'s frames of `mouse` at stamps inside `intervals`.
Sum sum_inside(const Run& r, std::size_t mouse, const std::vector<FaultInterval>& intervals) {
  Sum s;
  for (const Frame& f : r.frames)
    if (f.device == mouse && inside_any(intervals, f.t_us)) {
      s.x += f.dx;
      s.y += f.dy;
      ++s.frames;
    }
  return s;
}

// The first frame of `mouse` at or after t_us, INT64_MAX when none.
std::int64_t first_frame_from(const Run& r, std::size_t mouse, std::int64_t t_us) {
  for (const Frame& f : r.frames)
    if (f.device == mouse && f.t_us >= t_us) return f.t_us;
  return INT64_MAX;
}

double period_us(const SimulatedMouse& m) { return 1e6 / m.poll_hz; }

QString interval_text(const FaultInterval& f) {
  return QStringLiteral("mouse %1 %2 [%3, %4) µs").arg(f.mouse).arg(QString::fromUtf8(to_string(f.kind))).arg(f.begin_us).arg(f.end_us);
}

}  // namespace

class TestSimulatorFaults : public QObject {
  Q_OBJECT
 private slots:
  void fixed_lift_off_silences_and_loses_the_motion() {
    // Forward 0.55 m at 0.1 m/s (cruise from 1.6 s to 6.3 s): mouse 3 is
    // lifted from 3 s for 0.5 s, i.e. 50 mm of the push never reach it.
    SimulatedRobot robot = default_simulated_robot();
    robot.mice[2].lift_offs = {LiftOff{3.0, 0.5}};
    SimulationOptions o;
    o.scenario = Scenario::forward;
    o.noise = false;
    const auto faults = simulated_faults(robot, o);
    QCOMPARE(faults.size(), std::size_t{1});
    QCOMPARE(faults[0].mouse, std::size_t{2});
    QCOMPARE(faults[0].kind, SimulatedFault::lifted);
    QCOMPARE(faults[0].begin_us, std::int64_t{3'000'000});
    QCOMPARE(faults[0].end_us, std::int64_t{3'500'000});
    QVERIFY(faults[0].lost_begin_us == faults[0].begin_us && faults[0].lost_end_us == faults[0].end_us);
    const Run r = run(robot, o);
    QCOMPARE(sum_of(r, 2, 3'000'000, 3'500'000).frames, std::size_t{0});
    // Resumes at its first poll after landing: 1 ms at 1 kHz, + 0.45 ms jitter at most.
    const std::int64_t back = first_frame_from(r, 2, 3'500'000);
    QVERIFY2(back - 3'500'000 <= 1450, qPrintable(QString::number(back)));
    // The others are untouched, and mouse 3 misses 50 mm: up to one poll
    // of 0.1 mm on either side of the interval, plus a count of rounding.
    SimulatedRobot healthy = default_simulated_robot();
    const Run clean = run(healthy, o);
    for (std::size_t i : {0u, 1u, 3u}) QCOMPARE(sum_of(r, i).frames, sum_of(clean, i).frames);
    // A θ≈π mouse pushed forward counts along REL_Y: c_y counts per metre.
    const double lost_counts = static_cast<double>(sum_of(clean, 2).y - sum_of(r, 2).y);
    const double counts_per_mm = robot.mice[2].truth.counts_per_m.y * 1e-3;
    const double expected = 50.0 * counts_per_mm;
    QVERIFY2(std::abs(std::abs(lost_counts) - expected) <= 0.2 * counts_per_mm + 1,
             qPrintable(QStringLiteral("lost %1 counts, expected %2").arg(lost_counts).arg(expected)));
  }

  void lifted_frames_agree_with_the_truth_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("scenario");
    QTest::addColumn<int>("seed");
    QTest::newRow("one lifting, arcs 60 s") << QStringLiteral("five-one-lifting.json") << int(Scenario::arcs) << 1;
    QTest::newRow("two failing, fast") << QStringLiteral("five-two-failing.json") << int(Scenario::fast) << 2;
    QTest::newRow("general, bumpy seams") << QStringLiteral("five-general.json") << int(Scenario::bumpy) << 3;
  }
  void lifted_frames_agree_with_the_truth() {
    // Exact agreement: a lifted poll registers nothing and sends nothing,
    // so the lifted run's counts are the healthy run's (the same engines)
    // minus exactly the healthy frames inside the lifted intervals — off by
    // at most one count of rounding per interval. An interval off by one
    // poll would move thousands of counts over a run.
    QFETCH(QString, file);
    QFETCH(int, scenario);
    QFETCH(int, seed);
    const SimulatedRobot robot = load_robot(qPrintable(file));
    SimulatedRobot healthy = robot;
    for (auto& m : healthy.mice) {
      m.lift_offs.clear();
      m.lift_off_rate_hz = 0;
    }
    SimulationOptions o;
    o.scenario = static_cast<Scenario>(scenario);
    o.seed = static_cast<std::uint64_t>(seed);
    o.duration_s = 60;
    const auto faults = simulated_faults(robot, o);
    const Run r = run(robot, o);
    // Seams belong to the bumpy drive: there is no healthy twin to compare with.
    const Run clean = o.scenario == Scenario::bumpy ? Run{} : run(healthy, o);
    std::size_t lifted_mice = 0;
    for (std::size_t i = 0; i < robot.mice.size(); ++i) {
      const auto lifted = of_kind(faults, i, SimulatedFault::lifted);
      if (lifted.empty()) continue;
      ++lifted_mice;
      QCOMPARE(sum_inside(r, i, lifted).frames, std::size_t{0});
      // Back at the first poll after landing while the robot moves.
      std::size_t resumed = 0;
      for (const FaultInterval& f : lifted) {
        const std::int64_t back = first_frame_from(r, i, f.end_us);
        if (back - f.end_us <= static_cast<std::int64_t>(1.45 * period_us(robot.mice[i])) + 1) ++resumed;
      }
      qInfo("mouse %zu: %zu lift-offs, %zu resumed within a poll", i + 1, lifted.size(), resumed);
      QVERIFY2(resumed >= lifted.size() * 3 / 4, "most lift-offs end while the robot moves");
      if (clean.frames.empty()) continue;
      const Sum all = sum_of(clean, i), in = sum_inside(clean, i, lifted), got = sum_of(r, i);
      QVERIFY2(in.frames > 0, "the healthy mouse reports inside the intervals");
      const auto slack = static_cast<std::int64_t>(lifted.size()) + 1;
      QVERIFY2(std::abs(got.x - (all.x - in.x)) <= slack && std::abs(got.y - (all.y - in.y)) <= slack,
               qPrintable(QStringLiteral("mouse %1: (%2, %3) against (%4, %5)")
                              .arg(i + 1).arg(got.x).arg(got.y).arg(all.x - in.x).arg(all.y - in.y)));
    }
    QVERIFY(lifted_mice >= 1);
  }

  void random_lift_offs_follow_their_rate() {
    // 0.4 per second of driving, 0.1–0.5 s each, on 10 minutes of arcs
    // (599.6 s driving): 240 lift-offs, of which a fraction
    // 1 − E[exp(−0.4·d)] = 0.112 start inside the previous one and merge
    // with it: 213 intervals, Poisson ±15 (1σ); assert ±25 %. They cover
    // 1 − exp(−0.4 · 0.3 s) = 11.3 % of the driving time (±0.7 %); ±2 %.
    SimulatedRobot robot = load_robot("five-one-lifting.json");
    SimulationOptions o;
    o.scenario = Scenario::arcs;
    o.duration_s = 600;
    const auto lifted = of_kind(simulated_faults(robot, o), 2, SimulatedFault::lifted);
    double total_s = 0, shortest = 1e9;
    for (const FaultInterval& f : lifted) {
      const double d = static_cast<double>(f.end_us - f.begin_us) * 1e-6;
      total_s += d;
      shortest = std::min(shortest, d);
    }
    const double n = static_cast<double>(lifted.size()), fraction = total_s / 599.6;
    qInfo("%zu lift-offs, %.1f %% of the driving time, shortest %.3f s", lifted.size(), 100 * fraction, shortest);
    QVERIFY2(std::abs(n - 213) <= 0.25 * 213, qPrintable(QString::number(n)));
    QVERIFY2(std::abs(fraction - 0.113) <= 0.02, qPrintable(QString::number(fraction)));
    QVERIFY(shortest >= 0.1 - 1e-6);
    // Only mouse 3 lifts, and another seed draws other moments.
    for (const FaultInterval& f : simulated_faults(robot, o)) QCOMPARE(f.mouse, std::size_t{2});
    o.seed = 2;
    const auto other = of_kind(simulated_faults(robot, o), 2, SimulatedFault::lifted);
    QVERIFY(!other.empty() && other[0].begin_us != lifted[0].begin_us);
  }

  void under_read_near_the_limit_data() {
    QTest::addColumn<double>("speed_over_limit");
    QTest::addColumn<double>("expected_ratio");  // -1: nothing reported
    QTest::newRow("0.85 of the limit") << 0.85 << 1.0;
    QTest::newRow("0.92") << 0.92 << 0.99;
    QTest::newRow("0.95") << 0.95 << 0.975;
    QTest::newRow("0.99") << 0.99 << 0.955;
    QTest::newRow("1.05: lost") << 1.05 << -1.0;
  }
  void under_read_near_the_limit() {
    // Forward 1 m at 0.5 m/s (ramps 0.25 s, cruise 1.75 s): every mouse's
    // sensor moves at exactly the robot's speed. One limit per row; over the
    // cruise the counts of each poll are compared with the healthy run's
    // (same stamps, noise off): ~6000 counts per mouse, rounding < 1e-3.
    QFETCH(double, speed_over_limit);
    QFETCH(double, expected_ratio);
    SimulationOptions o;
    o.scenario = Scenario::forward;
    o.distance_m = 1.0;
    o.push_speed_m_s = 0.5;
    o.accel_m_s2 = 2.0;
    o.noise = false;
    const SimulatedRobot healthy = default_simulated_robot();
    SimulatedRobot robot = healthy;
    for (auto& m : robot.mice) m.max_speed_mps = 0.5 / speed_over_limit;
    const Run r = run(robot, o), clean = run(healthy, o);
    const std::int64_t cruise_from = 1'450'000 + 100'000, cruise_to = 1'450'000 + 1'750'000;  // after the 0.2 s idle + ramp
    const auto faults = simulated_faults(robot, o);
    for (std::size_t i = 0; i < robot.mice.size(); ++i) {
      const Sum got = sum_of(r, i, cruise_from, cruise_to), want = sum_of(clean, i, cruise_from, cruise_to);
      const auto over = of_kind(faults, i, SimulatedFault::over_speed);
      if (expected_ratio < 0) {
        QCOMPARE(got.frames, std::size_t{0});
        QCOMPARE(over.size(), std::size_t{1});
        // Lost from where the ramp passes the limit itself: 0.476 m/s at 2 m/s² from 1.2 s.
        const double t_lost = 1.2 + robot.mice[i].max_speed_mps / 2.0;
        QVERIFY2(std::abs(static_cast<double>(over[0].lost_begin_us) * 1e-6 - t_lost) <= 1e-6 &&
                     over[0].lost_end_us > over[0].lost_begin_us && over[0].lost_end_us < over[0].end_us,
                 qPrintable(interval_text(over[0])));
        // Under-reading before it (24 ms at 1 kHz: reports), nothing past it.
        QVERIFY(sum_of(r, i, over[0].begin_us, over[0].lost_begin_us).frames > 0);
        QCOMPARE(sum_of(r, i, over[0].lost_begin_us, over[0].lost_end_us).frames, std::size_t{0});
        continue;
      }
      const double ratio = static_cast<double>(got.y) / static_cast<double>(want.y);
      qInfo("mouse %zu at %.2f of its limit: ratio %.4f", i + 1, speed_over_limit, ratio);
      QVERIFY2(std::abs(ratio - expected_ratio) <= 1e-3, qPrintable(QString::number(ratio, 'f', 5)));
      QCOMPARE(got.frames, want.frames);
      // The over-speed interval is where the speed passes 0.9 × the limit.
      QCOMPARE(over.size(), std::size_t{speed_over_limit > 0.9 ? 1u : 0u});
      if (over.empty()) continue;
      QCOMPARE(over[0].lost_begin_us, over[0].begin_us);  // never past the limit: nothing lost
      QCOMPARE(over[0].lost_end_us, over[0].begin_us);
      // On the ramp up (2 m/s² from 1.2 s): 0.9·limit / 2 after it starts.
      const double t_up = 1.2 + 0.9 * robot.mice[i].max_speed_mps / 2.0;
      QVERIFY2(std::abs(static_cast<double>(over[0].begin_us) * 1e-6 - t_up) <= 1e-6, qPrintable(interval_text(over[0])));
    }
  }

  void over_speed_on_the_fast_drive() {
    // The slow sensor (0.7 m/s) on the fast drive: past 0.7 m/s it sends
    // nothing, and its over-speed intervals are where its speed passes
    // 0.63 m/s. The healthy mice (3 m/s) never reach 2.7 m/s.
    const SimulatedRobot robot = load_robot("five-slow-sensor.json");
    SimulationOptions o;
    o.scenario = Scenario::fast;
    const auto faults = simulated_faults(robot, o);
    const Run r = run(robot, o);
    const auto over = of_kind(faults, 1, SimulatedFault::over_speed);
    double over_s = 0;
    for (const FaultInterval& f : over) over_s += static_cast<double>(f.end_us - f.begin_us) * 1e-6;
    qInfo("slow sensor: %zu over-speed intervals, %.2f s of 20 s; %zu frames in them", over.size(), over_s,
          sum_inside(r, 1, over).frames);
    QVERIFY2(over.size() >= 8 && over_s > 5, "over its limit on most straights, arcs and turns");
    for (std::size_t i : {0u, 2u, 3u, 4u}) QVERIFY(of_kind(faults, i, SimulatedFault::over_speed).empty());
    // Exactly: no frame where the truth says it is past its limit, and
    // reports (under-read) in the rest of each interval while it moves.
    std::size_t lost_intervals = 0, frames_below = 0;
    for (const FaultInterval& f : over) {
      if (f.lost_end_us == f.lost_begin_us) continue;
      ++lost_intervals;
      QVERIFY(f.begin_us < f.lost_begin_us && f.lost_end_us < f.end_us);
      QCOMPARE(sum_of(r, 1, f.lost_begin_us, f.lost_end_us).frames, std::size_t{0});
      frames_below += sum_of(r, 1, f.begin_us, f.lost_begin_us).frames;
    }
    QVERIFY(lost_intervals >= 8 && frames_below > 0);
    // Sensor speed from the truth (10 ms samples): no frame where it
    // exceeds the limit by more than the speed change over one sample and
    // one poll (2.5 m/s² · 12 ms + 5 rad/s … ≈ 0.06 m/s).
    const Vec2 m = robot.mice[1].truth.position_m;
    auto sensor_at = [&](const TimedPose& p) {
      const double c = std::cos(p.pose.phi_rad), s = std::sin(p.pose.phi_rad);
      return Vec2{p.pose.x_m + c * m.x - s * m.y, p.pose.y_m + s * m.x + c * m.y};
    };
    std::size_t fast_frames = 0, j = 1;
    for (const Frame& f : r.frames) {
      if (f.device != 1) continue;
      const double t = static_cast<double>(f.t_us) * 1e-6;
      while (j + 1 < r.truth.size() && r.truth[j].t_s < t) ++j;
      const Vec2 a = sensor_at(r.truth[j - 1]), b = sensor_at(r.truth[j]);
      const double v = std::hypot(b.x - a.x, b.y - a.y) / (r.truth[j].t_s - r.truth[j - 1].t_s);
      if (v > 0.7 + 0.06) ++fast_frames;
    }
    QCOMPARE(fast_frames, std::size_t{0});
  }

  void noise_gain_scales_the_noise() {
    // The noise engine draws the same numbers whatever the gain, so with
    // gain 10 each seed's count error is 10 × its error with gain 1, up to
    // rounding. Over 60 seeds the
    // spread is also 10 × noise_fraction·√L·c (±30 % as in tst_simulator).
    SimulatedRobot robot = load_robot("three-ideal-125hz.json");
    robot.mice.resize(1);
    robot.mice[0].noise_fraction = 1e-3;
    SimulatedRobot wrong = robot;
    wrong.mice[0].noise_gain = 10;
    SimulationOptions o;
    o.scenario = Scenario::forward;
    o.distance_m = 0.64;
    SimulationOptions exact = o;
    exact.noise = false;
    const Sum truth = sum_of(run(robot, exact), 0);
    double ss = 0;
    const int runs = 60;
    for (int seed = 1; seed <= runs; ++seed) {
      o.seed = static_cast<std::uint64_t>(seed);
      const Sum one = sum_of(run(robot, o), 0), ten = sum_of(run(wrong, o), 0);
      const double e1 = static_cast<double>(one.y - truth.y), e10 = static_cast<double>(ten.y - truth.y);
      // Each error is off its continuous noise by at most 1 count (the sum's
      // rounding and the truth's): 1 + 10 · 1.
      QVERIFY2(std::abs(e10 - 10 * e1) <= 11, qPrintable(QStringLiteral("seed %1: %2 vs 10 × %3").arg(seed).arg(e10).arg(e1)));
      ss += e10 * e10;
    }
    const double sd = std::sqrt(ss / runs), expected = 10 * 1e-3 * std::sqrt(0.64) * 64200.0;  // 514 counts
    qInfo("noise_gain 10: sd %.0f counts, expected %.0f", sd, expected);
    QVERIFY2(std::abs(sd - expected) <= 0.3 * expected, qPrintable(QString::number(sd)));
  }

  void stall_holds_the_counts() {
    // A stall skips polls; the next poll reports every count held. Nothing
    // is lost: the totals are those of the healthy run, each stall's release
    // report is exactly the healthy frames it replaces.
    SimulatedRobot robot = default_simulated_robot();
    robot.mice[1].stall_rate_hz = 2.0;
    robot.mice[1].stall_s = 0.05;
    SimulationOptions o;
    o.scenario = Scenario::arcs;
    const auto stalls = of_kind(simulated_faults(robot, o), 1, SimulatedFault::stalled);
    const Run r = run(robot, o), clean = run(default_simulated_robot(), o);
    qInfo("%zu stalls of mouse 2", stalls.size());
    QVERIFY(stalls.size() >= 10);
    QCOMPARE(sum_inside(r, 1, stalls).frames, std::size_t{0});
    const Sum a = sum_of(r, 1), b = sum_of(clean, 1);
    QCOMPARE(a.x, b.x);
    QCOMPARE(a.y, b.y);
    std::size_t checked = 0;
    for (const FaultInterval& f : stalls) {
      const std::int64_t release = first_frame_from(r, 1, f.end_us);
      if (release == INT64_MAX) continue;
      const Frame* out = nullptr;
      for (const Frame& fr : r.frames)
        if (fr.device == 1 && fr.t_us == release) out = &fr;
      const Sum held = sum_of(clean, 1, f.begin_us, release + 1);
      if (held.frames == 0) continue;  // stalled while still
      QCOMPARE(std::int64_t{out->dx}, held.x);
      QCOMPARE(std::int64_t{out->dy}, held.y);
      QVERIFY2(release - f.end_us <= std::llround(1.45 * period_us(robot.mice[1])) + 1,
               "released at the first poll after the stall");
      ++checked;
    }
    QVERIFY(checked >= stalls.size() / 2);
  }

  void surface_patch_scales_inside_only() {
    // Forward 0.55 m along world +x; the patch spans x 0.2–0.3 m: each
    // sensor is over it for 0.1 m, entering when its own x reaches 0.2 m.
    SimulatedRobot robot = default_simulated_robot();
    robot.surface_patches = {SurfacePatch{0.2, 0.3, -5, 5, 1.1}};
    SimulationOptions o;
    o.scenario = Scenario::forward;
    o.noise = false;
    const auto faults = simulated_faults(robot, o);
    const Run r = run(robot, o), clean = run(default_simulated_robot(), o);
    for (std::size_t i = 0; i < robot.mice.size(); ++i) {
      const auto patch = of_kind(faults, i, SimulatedFault::patch);
      QCOMPARE(patch.size(), std::size_t{1});
      // Entered where the sensor's x is 0.2 m (the sensor at x_robot + m.x): 0.1 m/s, so 1 µs = 0.1 µm.
      auto robot_x = [&](std::int64_t t_us) {
        const double t = static_cast<double>(t_us) * 1e-6;
        auto it = std::lower_bound(r.truth.begin(), r.truth.end(), t, [](const TimedPose& p, double v) { return p.t_s < v; });
        const TimedPose &b = *it, &a = *(it - 1);
        return a.pose.x_m + (b.pose.x_m - a.pose.x_m) * (t - a.t_s) / (b.t_s - a.t_s);
      };
      const double mx = robot.mice[i].truth.position_m.x;
      QVERIFY2(std::abs(robot_x(patch[0].begin_us) + mx - 0.2) < 1e-5 && std::abs(robot_x(patch[0].end_us) + mx - 0.3) < 1e-5,
               qPrintable(interval_text(patch[0])));
      const Sum in = sum_inside(r, i, patch), in_clean = sum_inside(clean, i, patch);
      const double ratio = static_cast<double>(in.y) / static_cast<double>(in_clean.y);
      QVERIFY2(std::abs(ratio - 1.1) <= 2.0 / std::abs(static_cast<double>(in_clean.y)) + 1e-3, qPrintable(QString::number(ratio)));
      // Before and after: the healthy counts (after, shifted by the patch's extra, rounded).
      const Sum before = sum_of(r, i, INT64_MIN, patch[0].begin_us), before_clean = sum_of(clean, i, INT64_MIN, patch[0].begin_us);
      QCOMPARE(before.y, before_clean.y);
      const Sum after = sum_of(r, i, patch[0].end_us), after_clean = sum_of(clean, i, patch[0].end_us);
      QVERIFY2(std::abs(after.y - after_clean.y) <= 2, qPrintable(QStringLiteral("%1 vs %2").arg(after.y).arg(after_clean.y)));
    }
  }

  void bumpy_seams_lift_each_mouse_briefly() {
    // Seams every 0.5 m both ways, lifting a sensor within 15 mm for at
    // most 0.2 s: at 0.25–0.4 m/s a crossing at right angles lasts 75–120 ms.
    const SimulatedRobot robot = load_robot("five-general.json");
    SimulationOptions o;
    o.scenario = Scenario::bumpy;
    const auto faults = simulated_faults(robot, o);
    const Run r = run(robot, o);
    const double span = r.truth.back().t_s - r.truth.front().t_s;
    QVERIFY2(span >= 30 && span < 40, qPrintable(QString::number(span)));
    std::vector<std::int64_t> first_begin;
    for (std::size_t i = 0; i < robot.mice.size(); ++i) {
      const auto lifted = of_kind(faults, i, SimulatedFault::lifted);
      std::vector<double> d;
      for (const FaultInterval& f : lifted) d.push_back(static_cast<double>(f.end_us - f.begin_us) * 1e-6);
      std::sort(d.begin(), d.end());
      QVERIFY(d.size() >= 10);
      const double med = d[d.size() / 2];
      qInfo("mouse %zu: %zu seam lift-offs, median %.3f s, in [%.3f, %.3f] s", i + 1, d.size(), med, d.front(), d.back());
      QVERIFY2(med >= 0.05 && med <= 0.2, qPrintable(QString::number(med)));
      QVERIFY2(d.back() <= 0.2 + 1e-6, "capped: a sensor along a seam refocuses");
      QCOMPARE(sum_inside(r, i, lifted).frames, std::size_t{0});
      first_begin.push_back(lifted[0].begin_us);
      // At each interval's start the sensor is within 15 mm of a seam (truth at 10 ms: ±4 mm).
      const Vec2 m = robot.mice[i].truth.position_m;
      for (const FaultInterval& f : lifted) {
        const double t = static_cast<double>(f.begin_us) * 1e-6;
        auto it = std::lower_bound(r.truth.begin(), r.truth.end(), t, [](const TimedPose& p, double v) { return p.t_s < v; });
        const Pose2& p = it->pose;
        const double x = p.x_m + std::cos(p.phi_rad) * m.x - std::sin(p.phi_rad) * m.y;
        const double y = p.y_m + std::sin(p.phi_rad) * m.x + std::cos(p.phi_rad) * m.y;
        const double dist = std::min(std::abs(std::remainder(x - 0.25, 0.5)), std::abs(std::remainder(y - 0.25, 0.5)));
        QVERIFY2(dist <= 0.015 + 0.004, qPrintable(QStringLiteral("%1: %2 m from a seam").arg(interval_text(f)).arg(dist)));
      }
    }
    // Each mouse at its own moments.
    std::sort(first_begin.begin(), first_begin.end());
    QVERIFY(std::adjacent_find(first_begin.begin(), first_begin.end()) == first_begin.end());
  }

  void faults_are_deterministic_for_a_seed() {
    SimulatedRobot robot = load_robot("five-two-failing.json");
    robot.mice[0].stall_rate_hz = 1;
    robot.surface_patches = {SurfacePatch{0.5, 1.0, 0.0, 1.0, 0.95}};
    SimulationOptions o;
    o.scenario = Scenario::bumpy;
    o.seed = 9;
    const Run a = run(robot, o), b = run(robot, o);
    QVERIFY(a.frames == b.frames);
    const auto fa = simulated_faults(robot, o), fb = simulated_faults(robot, o);
    QCOMPARE(fa.size(), fb.size());
    for (std::size_t k = 0; k < fa.size(); ++k)
      QVERIFY(fa[k].mouse == fb[k].mouse && fa[k].kind == fb[k].kind && fa[k].begin_us == fb[k].begin_us &&
              fa[k].end_us == fb[k].end_us);
    for (std::size_t k = 1; k < fa.size(); ++k) QVERIFY(fa[k - 1].begin_us <= fa[k].begin_us);  // time order
    for (SimulatedFault kind : {SimulatedFault::lifted, SimulatedFault::stalled, SimulatedFault::patch})
      QVERIFY2(std::any_of(fa.begin(), fa.end(), [&](const FaultInterval& f) { return f.kind == kind; }), to_string(kind));
  }

  void fault_names() {
    QCOMPARE(std::string(to_string(SimulatedFault::lifted)), std::string("lifted"));
    QCOMPARE(std::string(to_string(SimulatedFault::over_speed)), std::string("over_speed"));
    QCOMPARE(std::string(to_string(SimulatedFault::stalled)), std::string("stalled"));
    QCOMPARE(std::string(to_string(SimulatedFault::patch)), std::string("patch"));
  }

  void robots_built_in_code_are_checked() {
    Frame f[4];
    auto fails = [&](SimulatedRobot robot, const char* what) {
      auto n = make_simulator(robot, SimulationOptions{})->read(f);
      QVERIFY2(!n.ok() && n.error().message.find(what) != std::string::npos, what);
      QVERIFY(simulated_faults(robot, SimulationOptions{}).empty());
    };
    SimulatedRobot r = default_simulated_robot();
    r.mice[1].max_speed_mps = -1;
    fails(r, "mouse 1: max_speed_mps");
    r = default_simulated_robot();
    r.mice[0].lift_offs = {LiftOff{2.0, 0.0}};
    fails(r, "lift_offs");
    r = default_simulated_robot();
    r.mice[0].lift_off_min_s = 0.6;  // above the max
    fails(r, "lift_off_min_s");
    r = default_simulated_robot();
    r.mice[2].noise_gain = 0;
    fails(r, "noise_gain");
    r = default_simulated_robot();
    r.mice[2].stall_s = std::nan("");
    fails(r, "stall_s");
    r = default_simulated_robot();
    r.surface_patches = {SurfacePatch{1.0, 0.5, 0, 1, 1.1}};
    fails(r, "surface_patches[0]");
  }

  void shipped_fault_files() {
    // What the figures table relies on: five mice at general angles, one
    // fault per file, the rest as five-general.json.
    const SimulatedRobot general = load_robot("five-general.json");
    QCOMPARE(general.mice.size(), std::size_t{5});
    for (const auto& m : general.mice) {
      QCOMPARE(m.max_speed_mps, 3.0);
      QCOMPARE(m.truth.max_speed_mps, 3.0);
      QVERIFY(m.lift_offs.empty() && m.lift_off_rate_hz == 0 && m.noise_gain == 1 && m.stall_rate_hz == 0);
      QVERIFY(m.noise_fraction >= 4e-4 && m.noise_fraction <= 6e-4);
      QVERIFY(m.poll_hz == 125 || m.poll_hz == 500 || m.poll_hz == 1000);
    }
    std::size_t near_pi = 0;
    for (const auto& m : general.mice) near_pi += std::abs(std::remainder(m.truth.theta_rad - 3.14159265, 6.2831853)) < 0.3;
    QVERIFY(near_pi <= 1);
    QCOMPARE(load_robot("five-one-lifting.json").mice[2].lift_off_rate_hz, 0.4);
    const SimulatedRobot slow = load_robot("five-slow-sensor.json");
    QCOMPARE(slow.mice[1].max_speed_mps, 0.7);
    QCOMPARE(slow.mice[1].truth.max_speed_mps, 0.7);  // the calibration knows
    const SimulatedRobot height = load_robot("five-wrong-height.json");
    QCOMPARE(height.mice[3].noise_gain, 10.0);
    QCOMPARE(height.mice[3].scale_error, 0.97);
    const SimulatedRobot two = load_robot("five-two-failing.json");
    QCOMPARE(std::count_if(two.mice.begin(), two.mice.end(), [](const SimulatedMouse& m) { return m.lift_off_rate_hz > 0; }),
             std::ptrdiff_t{2});
  }
};

QTEST_GUILESS_MAIN(TestSimulatorFaults)
#include "tst_simulator_faults.moc"
