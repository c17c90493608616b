// SPDX-License-Identifier: MIT
// The simulator against the truth it claims: trajectories end where the
// geometry says, every mouse's summed counts equal counts_for() of its
// sensor's integrated robot-frame displacement (only quantisation when noise
// is off), polling, determinism, faults, the mice files.
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include "all_frames.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/simulator.hpp"

using namespace odomice;

namespace {

constexpr double kPi = std::numbers::pi;

std::string mice_file(const char* name) {
  return std::string(ODOMICE_RESOURCES_DIR) + "/mice/" + name;
}

SimulatedRobot load_robot(const char* name) {
  auto robot = load_simulated_robot(mice_file(name));
  if (!robot) qFatal("%s", robot.error().message.c_str());
  return std::move(robot).value();
}

using Run = odomice::test::AllFrames;

Run run(const SimulatedRobot& robot, const SimulationOptions& options) {
  Run r = odomice::test::simulate_all(robot, options);
  if (!r.at_end) qFatal("read returned 0 before the end");
  return r;
}

struct Sum {
  std::int64_t x = 0, y = 0;
  std::size_t frames = 0;
};

std::vector<Sum> sums(const Run& r) {
  std::vector<Sum> s(r.devices.size());
  for (const Frame& f : r.frames) {
    s[f.device].x += f.dx;
    s[f.device].y += f.dy;
    ++s[f.device].frames;
  }
  return s;
}

// The counts a mouse must report for a robot-frame body motion (V, Ω): its
// sensor moves by V + Ω·J·m (docs/design.md#estimation), times the scale factors.
Vec2 expected_counts(const SimulatedMouse& m, double surface_scale, Vec2 v, double omega) {
  const Vec2 d{v.x - omega * m.truth.position_m.y, v.y + omega * m.truth.position_m.x};
  const Vec2 c = m.truth.counts_for(d);
  const double gain = surface_scale * m.scale_error;
  return Vec2{gain * c.x, gain * c.y};
}

// Quantisation only: the reports are differences of the rounded cumulative
// count, so their sum is the true count rounded — off by at most 0.5.
constexpr double kQuantisationCounts = 1.0;

void verify_sums(const Run& r, const SimulatedRobot& robot, Vec2 v, double omega) {
  const auto s = sums(r);
  QCOMPARE(s.size(), robot.mice.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec2 e = expected_counts(robot.mice[i], robot.surface_scale, v, omega);
    QVERIFY2(std::abs(static_cast<double>(s[i].x) - e.x) <= kQuantisationCounts &&
                 std::abs(static_cast<double>(s[i].y) - e.y) <= kQuantisationCounts,
             qPrintable(QStringLiteral("mouse %1: sums (%2, %3), expected (%4, %5)")
                            .arg(i).arg(s[i].x).arg(s[i].y).arg(e.x, 0, 'f', 2).arg(e.y, 0, 'f', 2)));
  }
}

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

QString pose_text(const Pose2& p) {
  return QStringLiteral("(%1, %2, %3)").arg(p.x_m, 0, 'g', 12).arg(p.y_m, 0, 'g', 12).arg(p.phi_rad, 0, 'g', 12);
}

// The truth is analytic: only floating-point rounding separates it from the geometry.
constexpr double kExact = 1e-9;

SimulationOptions ideal(Scenario scenario) {
  SimulationOptions o;
  o.scenario = scenario;
  o.noise = false;
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// FNV-1a over every frame's stamp, device, kind and counts: a fingerprint of a stream.
std::uint64_t checksum(const std::vector<Frame>& frames) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::int64_t v) {
    for (int b = 0; b < 8; ++b) {
      h ^= static_cast<std::uint64_t>(v >> (8 * b)) & 0xFFu;
      h *= 1099511628211ull;
    }
  };
  for (const Frame& f : frames) {
    mix(f.t_us);
    mix(f.device);
    mix(static_cast<std::int64_t>(f.kind));
    mix(f.dx);
    mix(f.dy);
  }
  return h;
}

}  // namespace

class TestSimulator : public QObject {
  Q_OBJECT
 private slots:
  void forward_sums_match_geometry_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("distance_m");
    QTest::newRow("default 0.55 m") << QStringLiteral("default.json") << 0.55;
    QTest::newRow("three ideal 0.55 m") << QStringLiteral("three-ideal-125hz.json") << 0.55;
    QTest::newRow("default backwards 0.3 m") << QStringLiteral("default.json") << -0.3;
  }
  void forward_sums_match_geometry() {
    QFETCH(QString, file);
    QFETCH(double, distance_m);
    const SimulatedRobot robot = load_robot(qPrintable(file));
    SimulationOptions o = ideal(Scenario::forward);
    o.distance_m = distance_m;
    const Run r = run(robot, o);
    verify_sums(r, robot, Vec2{distance_m, 0.0}, 0.0);
    const Pose2 end = r.truth.back().pose;
    QVERIFY2(near(end.x_m, distance_m, kExact) && near(end.y_m, 0, kExact) && near(end.phi_rad, 0, kExact),
             qPrintable(pose_text(end)));
    QCOMPARE(r.truth.front().t_s, 1.0);
    QCOMPARE(r.truth.front().pose.x_m, 0.0);
  }

  void counts_follow_the_truth_in_time() {
    // Every report carries the counts up to its own stamp: the cumulative
    // counts at each frame equal counts_for(truth at that instant). Truth at
    // 1 ms, linearly interpolated: at ≤ 0.25 m/s² the interpolation is off
    // by < ⅛·a·dt² = 3e-8 m (0.002 counts); quantisation allows 1 count.
    const SimulatedRobot robot = default_simulated_robot();
    SimulationOptions o = ideal(Scenario::forward);
    o.truth_period_s = 0.001;
    const Run r = run(robot, o);
    auto x_at = [&](double t) {
      auto it = std::lower_bound(r.truth.begin(), r.truth.end(), t,
                                 [](const TimedPose& p, double v) { return p.t_s < v; });
      if (it == r.truth.begin()) return it->pose.x_m;
      const TimedPose &b = *it, &a = *(it - 1);
      return a.pose.x_m + (b.pose.x_m - a.pose.x_m) * (t - a.t_s) / (b.t_s - a.t_s);
    };
    std::vector<Sum> cum(robot.mice.size());
    double worst = 0;
    for (const Frame& f : r.frames) {
      cum[f.device].x += f.dx;
      cum[f.device].y += f.dy;
      const Vec2 e = expected_counts(robot.mice[f.device], 1.0, Vec2{x_at(static_cast<double>(f.t_us) * 1e-6), 0}, 0);
      worst = std::max({worst, std::abs(static_cast<double>(cum[f.device].x) - e.x),
                        std::abs(static_cast<double>(cum[f.device].y) - e.y)});
    }
    QVERIFY2(worst <= kQuantisationCounts, qPrintable(QStringLiteral("worst %1 counts").arg(worst)));
  }

  void nothing_to_drive() {
    SimulationOptions o = ideal(Scenario::forward);
    o.distance_m = 0;
    o.idle_s = 0;
    const Run r = run(default_simulated_robot(), o);
    QVERIFY(r.frames.empty());
    QCOMPARE(r.truth.size(), std::size_t{1});
  }

  void lateral_sums_match_geometry() {
    const SimulatedRobot robot = default_simulated_robot();
    SimulationOptions o = ideal(Scenario::lateral);
    o.distance_m = 0.4;
    const Run r = run(robot, o);
    verify_sums(r, robot, Vec2{0.0, 0.4}, 0.0);
    const Pose2 end = r.truth.back().pose;
    QVERIFY2(near(end.x_m, 0, kExact) && near(end.y_m, 0.4, kExact), qPrintable(pose_text(end)));
  }

  void spin_data() {
    QTest::addColumn<double>("turns");
    QTest::newRow("1 CCW") << 1.0;
    QTest::newRow("2 CW") << -2.0;
    QTest::newRow("3.25 CCW") << 3.25;
  }
  void spin() {
    QFETCH(double, turns);
    const SimulatedRobot robot = default_simulated_robot();
    SimulationOptions o = ideal(Scenario::spin);
    o.turns = turns;
    const Run r = run(robot, o);
    const Pose2 end = r.truth.back().pose;
    const double expected_phi = std::remainder(2 * kPi * turns, 2 * kPi);
    QVERIFY2(near(end.x_m, 0, kExact) && near(end.y_m, 0, kExact) &&
                 near(std::remainder(end.phi_rad - expected_phi, 2 * kPi), 0, kExact),
             qPrintable(pose_text(end)));
    // In place: the origin never moves.
    for (const TimedPose& p : r.truth) QVERIFY(near(p.pose.x_m, 0, kExact) && near(p.pose.y_m, 0, kExact));
    verify_sums(r, robot, Vec2{}, 2 * kPi * turns);
  }

  void square_returns_to_start() {
    const SimulatedRobot robot = load_robot("three-ideal-125hz.json");
    SimulationOptions o = ideal(Scenario::square);
    const Run r = run(robot, o);
    const Pose2 end = r.truth.back().pose;
    QVERIFY2(near(end.x_m, 0, kExact) && near(end.y_m, 0, kExact) && near(end.phi_rad, 0, kExact),
             qPrintable(pose_text(end)));
    // Turn first (left), then move: the first side goes along +y, the square spans side_m.
    double max_x = -1, max_y = -1, min_x = 1;
    for (const TimedPose& p : r.truth) {
      max_x = std::max(max_x, p.pose.x_m);
      min_x = std::min(min_x, p.pose.x_m);
      max_y = std::max(max_y, p.pose.y_m);
    }
    QVERIFY2(near(max_y, 0.5, kExact) && near(min_x, -0.5, kExact) && near(max_x, 0, kExact),
             qPrintable(QStringLiteral("x in [%1, %2], max y %3").arg(min_x).arg(max_x).arg(max_y)));
    // Each side at 0.05 m/s and each 90° turn at 0.05 rad/s: over 4·(10 + 31.4) s.
    QVERIFY(r.truth.back().t_s - r.truth.front().t_s > 4 * (0.5 / 0.05 + (kPi / 2) / 0.05));
    // Net motion in the body frame: 4 sides forward, one full turn.
    verify_sums(r, robot, Vec2{4 * 0.5, 0.0}, 2 * kPi);
  }

  void umbmark_turns_the_right_way_data() {
    QTest::addColumn<int>("scenario");
    QTest::addColumn<double>("sign");
    QTest::newRow("cw") << static_cast<int>(Scenario::umbmark_cw) << -1.0;
    QTest::newRow("ccw") << static_cast<int>(Scenario::umbmark_ccw) << 1.0;
  }
  void umbmark_turns_the_right_way() {
    QFETCH(int, scenario);
    QFETCH(double, sign);
    const SimulatedRobot robot = load_robot("three-ideal-125hz.json");
    SimulationOptions o = ideal(static_cast<Scenario>(scenario));
    o.side_m = 1.0;
    const Run r = run(robot, o);
    const Pose2 end = r.truth.back().pose;
    QVERIFY2(near(end.x_m, 0, kExact) && near(end.y_m, 0, kExact) && near(end.phi_rad, 0, kExact),
             qPrintable(pose_text(end)));
    // Move first along +x, then the turn: CW (right turns) visits y < 0 only.
    double extreme_y = 0;
    for (const TimedPose& p : r.truth)
      if (std::abs(p.pose.y_m) > std::abs(extreme_y)) extreme_y = p.pose.y_m;
    QVERIFY2(near(extreme_y, sign * 1.0, kExact), qPrintable(QString::number(extreme_y)));
    verify_sums(r, robot, Vec2{4.0, 0.0}, sign * 2 * kPi);
  }

  void arcs_drive_about_2_5_m() {
    const SimulatedRobot robot = default_simulated_robot();
    const Run r = run(robot, ideal(Scenario::arcs));
    double length = 0, min_dphi = 0, max_dphi = 0;
    for (std::size_t i = 1; i < r.truth.size(); ++i) {
      const Pose2& a = r.truth[i - 1].pose;
      const Pose2& b = r.truth[i].pose;
      length += std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
      const double dphi = std::remainder(b.phi_rad - a.phi_rad, 2 * kPi);
      min_dphi = std::min(min_dphi, dphi);
      max_dphi = std::max(max_dphi, dphi);
    }
    // The pattern: straights 0.2 + 0.15 m, 90° arcs: left r 0.4 m, right
    // r 0.25 m, left r 0.45 m, left r 0.3 m.
    const double pattern_m = 0.2 + 0.15 + (0.4 + 0.25 + 0.45 + 0.3) * kPi / 2;
    const double net_turn = kPi;
    // Chords of 10 ms samples at ≤ 0.2 m/s on radii ≥ 0.25 m shorten an arc by
    // < 1e-6 relative: 0.1 mm covers it.
    QVERIFY2(near(length, pattern_m, 1e-4), qPrintable(QString::number(length)));
    QVERIFY2(near(length, 2.5, 0.1), "about 2.5 m of path by default");
    QVERIFY2(min_dphi < 0 && max_dphi > 0, "turns both ways");
    QVERIFY(near(std::remainder(r.truth.back().pose.phi_rad - net_turn, 2 * kPi), 0, kExact));
    verify_sums(r, robot, Vec2{pattern_m, 0.0}, net_turn);
  }

  void arcs_duration_extends_the_drive() {
    SimulationOptions o = ideal(Scenario::arcs);
    o.duration_s = 120;
    const Run r = run(load_robot("three-ideal-125hz.json"), o);
    const double span = r.truth.back().t_s - r.truth.front().t_s;
    // Whole arcs are added until the duration is reached: at most one more piece (< 10 s).
    QVERIFY2(span >= 120 && span < 130, qPrintable(QString::number(span)));
    // About 100 truth poses per second, plus the end.
    QVERIFY(near(static_cast<double>(r.truth.size()), span * 100, 2));
  }

  void long_arcs_close_every_2_passes() {
    // Each pass of the pattern is one rigid motion turning 180°: two of them
    // are the identity, so a long drive stays on the table.
    const SimulatedRobot robot = load_robot("three-ideal-125hz.json");
    const Run one = run(robot, ideal(Scenario::arcs));
    const double pass_s = one.truth.back().t_s - one.truth.front().t_s - 0.4;  // minus the idles
    SimulationOptions o = ideal(Scenario::arcs);
    o.duration_s = 2 * pass_s + 0.4 - 0.01;  // just short of 2 passes: no 13th piece
    const Run twelve = run(robot, o);
    const Pose2 end = twelve.truth.back().pose;
    QVERIFY2(near(end.x_m, 0, kExact) && near(end.y_m, 0, kExact) && near(end.phi_rad, 0, kExact),
             qPrintable(pose_text(end)));
    double farthest = 0;
    for (const TimedPose& p : twelve.truth) farthest = std::max(farthest, std::hypot(p.pose.x_m, p.pose.y_m));
    // The loop spans x −0.30…1.45 m, y 0…1.40 m (computed offline): ≤ 1.89 m away.
    QVERIFY2(farthest < 1.9, qPrintable(QString::number(farthest)));
  }

  void idle_at_start_and_end() {
    const SimulatedRobot robot = default_simulated_robot();
    const Run r = run(robot, ideal(Scenario::forward));
    const double t0 = r.truth.front().t_s, t1 = r.truth.back().t_s;
    QVERIFY(!r.frames.empty());
    // Silent 0.2 s: no frame before t0 + 0.2 s; the last frame at most one
    // poll (8 ms at 125 Hz, plus its clamped jitter) after the motion stops.
    QVERIFY2(static_cast<double>(r.frames.front().t_us) * 1e-6 > t0 + 0.2, "mice silent at the start");
    QVERIFY2(static_cast<double>(r.frames.back().t_us) * 1e-6 <= t1 - 0.2 + 1.45 / 125.0, "mice silent at the end");
    QVERIFY(near(r.truth[r.truth.size() - 2].pose.x_m, 0.55, kExact));
    QVERIFY(near(r.truth[20].pose.x_m, 0, kExact));  // at 0.2 s the robot has not moved
  }

  void polling_and_order() {
    const SimulatedRobot robot = default_simulated_robot();  // 125, 500, 1000, 500 Hz
    SimulationOptions o;
    o.scenario = Scenario::arcs;
    const Run r = run(robot, o);
    for (std::size_t i = 1; i < r.frames.size(); ++i)
      QVERIFY2(r.frames[i - 1].t_us <= r.frames[i].t_us, "frames in time order across mice");
    std::vector<std::vector<double>> gaps(robot.mice.size());
    std::vector<std::int64_t> last(robot.mice.size(), -1);
    for (const Frame& f : r.frames) {
      QCOMPARE(f.kind, FrameKind::motion);
      QVERIFY2(f.dx != 0 || f.dy != 0, "no (0, 0) frame");
      QVERIFY(f.device < robot.mice.size());
      if (last[f.device] >= 0) gaps[f.device].push_back(static_cast<double>(f.t_us - last[f.device]));
      last[f.device] = f.t_us;
    }
    for (std::size_t i = 0; i < robot.mice.size(); ++i) {
      const double period_us = 1e6 / robot.mice[i].poll_hz;
      const double jitter_us = robot.mice[i].jitter_us;
      // While moving, the mouse reports at every poll: the median gap is the
      // period (gap jitter is symmetric); 1 µs for the stamps' resolution.
      const double med = median(gaps[i]);
      QVERIFY2(near(med, period_us, jitter_us / 4 + 1),
               qPrintable(QStringLiteral("mouse %1: median gap %2 µs, period %3 µs").arg(i).arg(med).arg(period_us)));
      // Consecutive polls differ by the difference of two jitters: std-dev
      // √2·σ. The estimate over > 1000 gaps is good to a few per cent; ±30 %.
      double sum = 0, sum2 = 0;
      std::size_t n = 0;
      for (double g : gaps[i]) {
        if (std::abs(g - period_us) > 0.5 * period_us) continue;  // a skipped poll
        sum += g;
        sum2 += g * g;
        ++n;
      }
      QVERIFY(n > 1000);
      const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
      QVERIFY2(near(sd, std::sqrt(2.0) * jitter_us, 0.3 * std::sqrt(2.0) * jitter_us),
               qPrintable(QStringLiteral("mouse %1: gap std-dev %2 µs, jitter %3 µs").arg(i).arg(sd).arg(jitter_us)));
    }
  }

  void existing_streams_unchanged_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("scenario");
    QTest::addColumn<int>("seed");
    QTest::addColumn<double>("dropout");  // mouse 2's dropout_probability
    QTest::addColumn<quint64>("expected");
    QTest::addColumn<int>("frames");
    // Computed from the simulator BEFORE the fault models of issue 17 were
    // added (commit 86b71f7): without a fault key the streams must stay bit
    // for bit what they were, so every recorded figure and golden file holds.
    QTest::newRow("default arcs seed 1") << QStringLiteral("default.json") << int(Scenario::arcs) << 1 << 0.0
                                         << quint64(0x5d41fe02304dc2e2ull) << 36613;
    QTest::newRow("default square seed 3") << QStringLiteral("default.json") << int(Scenario::square) << 3 << 0.0
                                           << quint64(0x855a71fd6dd83241ull) << 315922;
    QTest::newRow("default spin seed 5") << QStringLiteral("default.json") << int(Scenario::spin) << 5 << 0.0
                                         << quint64(0x30cd6fe76e0adc42ull) << 27655;
    QTest::newRow("faulty arcs dropouts seed 2") << QStringLiteral("four-one-faulty.json") << int(Scenario::arcs) << 2
                                                 << 0.1 << quint64(0xd055b52ba35f1e4dull) << 35794;
  }
  void existing_streams_unchanged() {
    QFETCH(QString, file);
    QFETCH(int, scenario);
    QFETCH(int, seed);
    QFETCH(double, dropout);
    QFETCH(quint64, expected);
    QFETCH(int, frames);
    SimulatedRobot robot = load_robot(qPrintable(file));
    robot.mice[1].dropout_probability = dropout;
    SimulationOptions o;
    o.scenario = static_cast<Scenario>(scenario);
    o.seed = static_cast<std::uint64_t>(seed);
    const Run r = run(robot, o);
    const std::uint64_t sum = checksum(r.frames);
    qInfo("%s: %zu frames, checksum 0x%016llx", QTest::currentDataTag(), r.frames.size(),
          static_cast<unsigned long long>(sum));
    QCOMPARE(static_cast<int>(r.frames.size()), frames);
    QCOMPARE(quint64(sum), expected);
  }

  void deterministic_for_a_seed() {
    const SimulatedRobot robot = default_simulated_robot();
    SimulationOptions o;
    o.scenario = Scenario::arcs;
    o.seed = 42;
    const Run a = run(robot, o), b = run(robot, o);
    QVERIFY(a.frames == b.frames);
    QVERIFY(!a.frames.empty());
    o.seed = 43;
    const Run c = run(robot, o);
    QVERIFY2(a.frames != c.frames, "another seed gives other frames");
    // The truth does not depend on the seed.
    QCOMPARE(a.truth.size(), c.truth.size());
    QCOMPARE(a.truth.back().pose.x_m, c.truth.back().pose.x_m);
  }

  void read_in_small_chunks_gives_the_same_stream() {
    const SimulatedRobot robot = default_simulated_robot();
    SimulationOptions o;
    o.scenario = Scenario::forward;
    const Run whole = run(robot, o);
    auto source = make_simulator(robot, o);
    std::vector<Frame> frames;
    Frame one[3];
    for (;;) {
      auto n = source->read(std::span<Frame>(one, 3));
      QVERIFY(n.ok());
      if (*n == 0) break;
      frames.insert(frames.end(), one, one + *n);
    }
    QVERIFY(frames == whole.frames);
    auto again = source->read(std::span<Frame>(one, 3));
    QVERIFY(again.ok() && *again == 0 && source->at_end());
  }

  void remainder_carried_on_a_slow_drive() {
    // 1 m at 2 mm/s: a 1 kHz mouse sees 0.13 counts per poll, so nearly every
    // report is a single count made of carried fractions.
    const SimulatedRobot robot = default_simulated_robot();
    SimulationOptions o = ideal(Scenario::forward);
    o.distance_m = 1.0;
    o.push_speed_m_s = 0.002;
    const Run r = run(robot, o);
    verify_sums(r, robot, Vec2{1.0, 0.0}, 0.0);
    std::size_t single = 0, of_mouse3 = 0;
    for (const Frame& f : r.frames) {
      if (f.device != 2) continue;
      ++of_mouse3;
      if (std::abs(f.dx) + std::abs(f.dy) == 1) ++single;
    }
    QVERIFY2(single > of_mouse3 * 9 / 10, qPrintable(QStringLiteral("%1 of %2").arg(single).arg(of_mouse3)));
  }

  void noise_grows_with_sqrt_distance() {
    // With noise on, the error of the summed counts after a push of L metres
    // has std-dev noise_fraction·√(L·1 m)·c per axis (simulator.hpp). Over 60
    // seeds the std-dev estimate is good to ±9 % (1/√(2·60)); assert ±30 %.
    SimulatedRobot robot = load_robot("three-ideal-125hz.json");
    robot.mice.resize(1);
    robot.mice[0].noise_fraction = 1e-3;
    SimulationOptions o;
    o.scenario = Scenario::forward;
    o.distance_m = 0.64;
    const Vec2 e = expected_counts(robot.mice[0], 1.0, Vec2{0.64, 0.0}, 0.0);
    double sx = 0, sy = 0;
    const int runs = 60;
    for (int seed = 1; seed <= runs; ++seed) {
      o.seed = static_cast<std::uint64_t>(seed);
      const auto s = sums(run(robot, o));
      sx += std::pow(static_cast<double>(s[0].x) - e.x, 2);
      sy += std::pow(static_cast<double>(s[0].y) - e.y, 2);
    }
    const double expected_sd = 1e-3 * std::sqrt(0.64) * 64200.0;  // 51 counts
    const double sd_x = std::sqrt(sx / runs), sd_y = std::sqrt(sy / runs);
    QVERIFY2(near(sd_x, expected_sd, 0.3 * expected_sd) && near(sd_y, expected_sd, 0.3 * expected_sd),
             qPrintable(QStringLiteral("sd (%1, %2), expected %3").arg(sd_x).arg(sd_y).arg(expected_sd)));
  }

  void faulty_mouse_scale() {
    const SimulatedRobot robot = load_robot("four-one-faulty.json");
    QCOMPARE(robot.mice[2].scale_error, 1.2);
    const Run r = run(robot, ideal(Scenario::forward));
    verify_sums(r, robot, Vec2{0.55, 0.0}, 0.0);  // with its 1.2
    // And against a healthy mouse 3: 1.2× within 1 %.
    SimulatedMouse healthy = robot.mice[2];
    healthy.scale_error = 1.0;
    const Vec2 e = expected_counts(healthy, 1.0, Vec2{0.55, 0.0}, 0.0);
    const auto s = sums(r);
    const double ratio = static_cast<double>(s[2].y) / e.y;
    QVERIFY2(near(ratio, 1.2, 0.012), qPrintable(QString::number(ratio)));
  }

  void surface_scale_stretches_every_mouse() {
    SimulatedRobot robot = default_simulated_robot();
    robot.surface_scale = 0.97;
    const Run r = run(robot, ideal(Scenario::forward));
    verify_sums(r, robot, Vec2{0.55, 0.0}, 0.0);
    QVERIFY(std::abs(sums(r)[0].y) < std::llround(0.55 * 64200 * 0.98));
  }

  void dropouts_lose_reports() {
    SimulatedRobot robot = default_simulated_robot();
    SimulationOptions o = ideal(Scenario::arcs);
    const Run clean = run(robot, o);
    robot.mice[1].dropout_probability = 0.2;
    const Run lossy = run(robot, o);
    const auto a = sums(clean), b = sums(lossy);
    // Same seed, noise off: the same polls carry the same counts, and each
    // is lost with p = 0.2. Over ~8000 reports the kept fraction has
    // std-dev 0.0045: ±0.025 is > 5σ.
    const double kept = static_cast<double>(b[1].frames) / static_cast<double>(a[1].frames);
    QVERIFY2(a[1].frames > 5000, qPrintable(QString::number(a[1].frames)));
    QVERIFY2(near(kept, 0.8, 0.025), qPrintable(QString::number(kept)));
    // Lost reports take their counts with them (the path is ~2.5 m forward).
    QVERIFY2(std::abs(b[1].y) < std::abs(a[1].y) * 0.85, "counts lost");
    for (std::size_t i : {0u, 2u, 3u}) QCOMPARE(b[i].frames, a[i].frames);  // the others untouched
  }

  void devices_match_the_calibration() {
    const SimulatedRobot robot = default_simulated_robot();
    auto source = make_simulator(robot, SimulationOptions{});
    const auto devices = source->devices();
    QCOMPARE(devices.size(), std::size_t{4});
    QCOMPARE(devices[1].name, std::string("odomice simulated mouse 2"));
    QCOMPARE(devices[1].port, std::string("sim-2"));
    QCOMPARE(devices[1].node, std::string("/dev/input/sim-2"));
    auto from_file = load_calibration(mice_file("default.json"));
    QVERIFY(from_file.ok());
    for (const Calibration& cal : {calibration_of(robot), *from_file}) {
      auto match = match_devices(cal, devices);
      QVERIFY2(match.ok(), match.ok() ? "" : match.error().message.c_str());
      QCOMPARE(*match, (std::vector<int>{0, 1, 2, 3}));
    }
    // Mice without device fields get the same defaults.
    SimulatedRobot bare = robot;
    for (auto& m : bare.mice) m.truth.device = {};
    auto bare_devices = make_simulator(bare, SimulationOptions{})->devices();
    QVERIFY(bare_devices == devices);
    QVERIFY(match_devices(calibration_of(bare), devices).ok());
  }

  void default_robot_is_the_default_file() {
    const SimulatedRobot a = default_simulated_robot();
    const SimulatedRobot b = load_robot("default.json");
    QCOMPARE(a.mice.size(), std::size_t{4});
    QCOMPARE(a.mice.size(), b.mice.size());
    QCOMPARE(a.surface_scale, b.surface_scale);
    for (std::size_t i = 0; i < a.mice.size(); ++i) {
      const SimulatedMouse &x = a.mice[i], &y = b.mice[i];
      QVERIFY(x.truth.device == y.truth.device);
      QCOMPARE(x.truth.theta_rad, y.truth.theta_rad);
      QVERIFY(x.truth.position_m == y.truth.position_m);
      QVERIFY(x.truth.counts_per_m == y.truth.counts_per_m);
      QCOMPARE(x.poll_hz, y.poll_hz);
      QCOMPARE(x.jitter_us, y.jitter_us);
      QCOMPARE(x.noise_fraction, y.noise_fraction);
      QCOMPARE(x.scale_error, y.scale_error);
      QCOMPARE(x.dropout_probability, y.dropout_probability);
    }
    // The paper's Table 1: θ 179.7°, 179.6°, 179.8°; (7.82, −12.94) cm, 642 units/cm in y.
    QVERIFY(near(a.mice[0].truth.theta_rad * 180 / kPi, 179.7, 1e-5));
    QVERIFY(near(a.mice[2].truth.position_m.y, 0.1910, 1e-12));
    QCOMPARE(a.mice[0].truth.counts_per_m.y, 64200.0);
    std::vector<double> rates;
    for (const auto& m : a.mice) rates.push_back(m.poll_hz);
    QVERIFY(std::count(rates.begin(), rates.end(), 125.0) && std::count(rates.begin(), rates.end(), 1000.0));
  }

  void shipped_files_load() {
    const SimulatedRobot ideal3 = load_robot("three-ideal-125hz.json");
    QCOMPARE(ideal3.mice.size(), std::size_t{3});
    for (const auto& m : ideal3.mice) {
      QCOMPARE(m.poll_hz, 125.0);
      QCOMPARE(m.noise_fraction, 0.0);
      QCOMPARE(m.jitter_us, 0.0);
    }
    const SimulatedRobot faulty = load_robot("four-one-faulty.json");
    QCOMPARE(faulty.mice.size(), std::size_t{4});
    QCOMPARE(std::count_if(faulty.mice.begin(), faulty.mice.end(),
                           [](const SimulatedMouse& m) { return m.scale_error != 1.0; }),
             std::ptrdiff_t{1});
  }

  void bad_mice_files_name_the_field_data() {
    QTest::addColumn<QString>("simulation");  // replaces mice[1]'s "simulation" object
    QTest::addColumn<QString>("top");         // the top-level "simulation" object
    QTest::addColumn<QString>("field");
    const QString ok = QStringLiteral("{}");
    QTest::newRow("poll_hz negative") << QStringLiteral(R"({"poll_hz": -5})") << ok << QStringLiteral("mice[1].simulation.poll_hz");
    QTest::newRow("poll_hz string") << QStringLiteral(R"({"poll_hz": "fast"})") << ok << QStringLiteral("mice[1].simulation.poll_hz");
    QTest::newRow("jitter negative") << QStringLiteral(R"({"jitter_us": -1})") << ok << QStringLiteral("mice[1].simulation.jitter_us");
    QTest::newRow("noise huge") << QStringLiteral(R"({"noise_fraction": 3})") << ok << QStringLiteral("mice[1].simulation.noise_fraction");
    QTest::newRow("scale zero") << QStringLiteral(R"({"scale_error": 0})") << ok << QStringLiteral("mice[1].simulation.scale_error");
    QTest::newRow("dropout 1") << QStringLiteral(R"({"dropout_probability": 1})") << ok << QStringLiteral("mice[1].simulation.dropout_probability");
    QTest::newRow("not an object") << QStringLiteral("[1]") << ok << QStringLiteral("mice[1].simulation");
    QTest::newRow("surface_scale") << ok << QStringLiteral(R"({"surface_scale": null})") << QStringLiteral("simulation.surface_scale");
    QTest::newRow("misspelt key") << QStringLiteral(R"({"poll_rate": 500})") << ok << QStringLiteral("mice[1].simulation.poll_rate is not a simulation key");
    QTest::newRow("misspelt top key") << ok << QStringLiteral(R"({"surface": 1})") << QStringLiteral("simulation.surface is not");
    QTest::newRow("top not an object") << ok << QStringLiteral("7") << QStringLiteral("field simulation must");
    QTest::newRow("max_speed negative") << QStringLiteral(R"({"max_speed_mps": -0.7})") << ok << QStringLiteral("mice[1].simulation.max_speed_mps must be a speed in [0, 20]");
    QTest::newRow("lift_offs not an array") << QStringLiteral(R"({"lift_offs": {"t_s": 2}})") << ok << QStringLiteral("mice[1].simulation.lift_offs must be an array");
    QTest::newRow("lift_off without duration") << QStringLiteral(R"({"lift_offs": [{"t_s": 2}]})") << ok << QStringLiteral("mice[1].simulation.lift_offs[0].duration_s is missing");
    QTest::newRow("lift_off zero duration") << QStringLiteral(R"({"lift_offs": [{"t_s": 2, "duration_s": 0.1}, {"t_s": 3, "duration_s": 0}]})") << ok << QStringLiteral("mice[1].simulation.lift_offs[1].duration_s must be a duration");
    QTest::newRow("lift_off before 0") << QStringLiteral(R"({"lift_offs": [{"t_s": -1, "duration_s": 0.2}]})") << ok << QStringLiteral("lift_offs[0].t_s must be >= 0");
    QTest::newRow("lift_off misspelt") << QStringLiteral(R"({"lift_offs": [{"t": 2, "duration_s": 0.2}]})") << ok << QStringLiteral("lift_offs[0].t is not a simulation key");
    QTest::newRow("lift_off_rate negative") << QStringLiteral(R"({"lift_off_rate_hz": -1})") << ok << QStringLiteral("mice[1].simulation.lift_off_rate_hz must be a rate");
    QTest::newRow("lift_off_duration reversed") << QStringLiteral(R"({"lift_off_duration_s": [0.5, 0.1]})") << ok << QStringLiteral("mice[1].simulation.lift_off_duration_s must be [min, max]");
    QTest::newRow("lift_off_duration one number") << QStringLiteral(R"({"lift_off_duration_s": 0.3})") << ok << QStringLiteral("mice[1].simulation.lift_off_duration_s must be an array of 2 numbers");
    QTest::newRow("noise_gain zero") << QStringLiteral(R"({"noise_gain": 0})") << ok << QStringLiteral("mice[1].simulation.noise_gain must be a number in (0, 1000]");
    QTest::newRow("stall_rate string") << QStringLiteral(R"({"stall_rate_hz": "often"})") << ok << QStringLiteral("mice[1].simulation.stall_rate_hz must be a number");
    QTest::newRow("stall_s zero") << QStringLiteral(R"({"stall_s": 0})") << ok << QStringLiteral("mice[1].simulation.stall_s must be a duration in (0, 10]");
    QTest::newRow("patches not an array") << ok << QStringLiteral(R"({"surface_patches": 1})") << QStringLiteral("simulation.surface_patches must be an array");
    QTest::newRow("patch empty x") << ok << QStringLiteral(R"({"surface_patches": [{"x_m": [1, 1], "y_m": [0, 1], "scale": 1.1}]})") << QStringLiteral("simulation.surface_patches[0].x_m must be [min, max]");
    QTest::newRow("patch without scale") << ok << QStringLiteral(R"({"surface_patches": [{"x_m": [0, 1], "y_m": [0, 1]}]})") << QStringLiteral("simulation.surface_patches[0].scale is missing");
    QTest::newRow("patch scale 0") << ok << QStringLiteral(R"({"surface_patches": [{"x_m": [0, 1], "y_m": [0, 1], "scale": 0}]})") << QStringLiteral("simulation.surface_patches[0].scale must be a number in [0.1, 10]");
    QTest::newRow("patch not an object") << ok << QStringLiteral(R"({"surface_patches": [3]})") << QStringLiteral("simulation.surface_patches[0] must be an object");
  }
  void bad_mice_files_name_the_field() {
    QFETCH(QString, simulation);
    QFETCH(QString, top);
    QFETCH(QString, field);
    const QString text = QStringLiteral(
        R"({"format": "odomice-calibration", "version": 1, "simulation": %1, "mice": [
          {"device": {"port": "a"}, "theta_rad": 0, "position_m": [0, 0.1], "counts_per_m": [60000, 60000]},
          {"device": {"port": "b"}, "theta_rad": 0, "position_m": [0, -0.1], "counts_per_m": [60000, 60000],
           "simulation": %2}]})").arg(top, simulation);
    auto robot = parse_simulated_robot(text.toStdString(), "bad.json");
    QVERIFY(!robot.ok());
    QCOMPARE(robot.error().code, Errc::parse_error);
    const QString message = QString::fromStdString(robot.error().message);
    QVERIFY2(message.startsWith(QStringLiteral("bad.json: ")) && message.contains(field), qPrintable(message));
  }

  void fault_keys_are_read() {
    auto robot = parse_simulated_robot(R"({"format": "odomice-calibration", "version": 1,
        "simulation": {"surface_patches": [{"x_m": [0.5, 1.0], "y_m": [-0.2, 0.3], "scale": 0.97}]},
        "mice": [
          {"device": {"port": "a"}, "theta_rad": 0, "position_m": [0, 0.1], "counts_per_m": [60000, 60000]},
          {"device": {"port": "b"}, "theta_rad": 0, "position_m": [0, -0.1], "counts_per_m": [60000, 60000],
           "simulation": {"max_speed_mps": 0.7, "lift_offs": [{"t_s": 2.5, "duration_s": 0.3}],
                          "lift_off_rate_hz": 0.4, "lift_off_duration_s": [0.1, 0.6], "noise_gain": 8,
                          "stall_rate_hz": 0.5, "stall_s": 0.08}}]})", "faults.json");
    QVERIFY2(robot.ok(), robot.ok() ? "" : robot.error().message.c_str());
    const SimulatedMouse& m = robot->mice[1];
    QCOMPARE(m.max_speed_mps, 0.7);
    QCOMPARE(m.lift_offs.size(), std::size_t{1});
    QCOMPARE(m.lift_offs[0].t_s, 2.5);
    QCOMPARE(m.lift_offs[0].duration_s, 0.3);
    QCOMPARE(m.lift_off_rate_hz, 0.4);
    QCOMPARE(m.lift_off_min_s, 0.1);
    QCOMPARE(m.lift_off_max_s, 0.6);
    QCOMPARE(m.noise_gain, 8.0);
    QCOMPARE(m.stall_rate_hz, 0.5);
    QCOMPARE(m.stall_s, 0.08);
    QCOMPARE(robot->surface_patches.size(), std::size_t{1});
    const SurfacePatch& p = robot->surface_patches[0];
    QVERIFY(p.x_min_m == 0.5 && p.x_max_m == 1.0 && p.y_min_m == -0.2 && p.y_max_m == 0.3 && p.scale == 0.97);
    // Mouse 1 has no fault key: the defaults, which change nothing.
    const SimulatedMouse& a = robot->mice[0];
    QVERIFY(a.max_speed_mps == 0 && a.lift_offs.empty() && a.lift_off_rate_hz == 0 && a.noise_gain == 1 &&
            a.stall_rate_hz == 0);
  }

  void fast_drive_is_match_like_data() {
    QTest::addColumn<double>("duration_s");
    QTest::addColumn<double>("expected_span_s");
    QTest::newRow("default 20 s") << 0.0 << 20.0;
    QTest::newRow("60 s") << 60.0 << 60.0;
  }
  void fast_drive_is_match_like() {
    // Peaks ≥ 1.5 m/s and ≥ 4 rad/s from the truth (10 ms chords: the
    // speed is their mean over 10 ms, 2.5 m/s² · 5 ms = 0.0125 m/s below
    // the 1.6 m/s peak at worst); accelerations as a match robot's.
    QFETCH(double, duration_s);
    QFETCH(double, expected_span_s);
    SimulationOptions o = ideal(Scenario::fast);
    o.duration_s = duration_s;
    o.truth_period_s = 0.005;
    const Run r = run(load_robot("three-ideal-125hz.json"), o);
    const double span = r.truth.back().t_s - r.truth.front().t_s;
    QVERIFY2(span >= expected_span_s && span < expected_span_s + 2.5, qPrintable(QString::number(span)));
    double v_max = 0, w_max = 0, a_max = 0, alpha_max = 0, prev_v = 0, prev_w = 0;
    double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
    bool reversed = false, turned_cw = false;
    for (std::size_t i = 1; i + 1 < r.truth.size(); ++i) {
      const Pose2 &a = r.truth[i - 1].pose, &b = r.truth[i].pose;
      const double dt = r.truth[i].t_s - r.truth[i - 1].t_s;
      const double v = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) / dt;
      const double w = std::remainder(b.phi_rad - a.phi_rad, 2 * kPi) / dt;
      const double ahead = std::cos(a.phi_rad) * (b.x_m - a.x_m) + std::sin(a.phi_rad) * (b.y_m - a.y_m);
      reversed = reversed || ahead < -1e-4;
      turned_cw = turned_cw || w < -3;
      if (i > 1) {
        a_max = std::max(a_max, std::abs(v - prev_v) / dt);
        alpha_max = std::max(alpha_max, std::abs(w - prev_w) / dt);
      }
      prev_v = v;
      prev_w = w;
      v_max = std::max(v_max, v);
      w_max = std::max(w_max, std::abs(w));
      x_min = std::min(x_min, b.x_m), x_max = std::max(x_max, b.x_m);
      y_min = std::min(y_min, b.y_m), y_max = std::max(y_max, b.y_m);
    }
    qInfo("fast: %.1f s, peaks %.2f m/s %.2f rad/s, %.2f m/s² %.1f rad/s², x [%.2f, %.2f] y [%.2f, %.2f] m", span, v_max,
          w_max, a_max, alpha_max, x_min, x_max, y_min, y_max);
    QVERIFY2(v_max >= 1.5 && v_max <= 1.6 + 1e-6, qPrintable(QString::number(v_max)));
    QVERIFY2(w_max >= 4.0 && w_max <= 5.0 + 1e-6, qPrintable(QString::number(w_max)));
    // Chord speeds change by at most accel · dt between samples, so their
    // differences bound the acceleration (+ a little for chord vs. arc).
    QVERIFY2(a_max <= 2.5 * 1.01 && a_max >= 2.0, qPrintable(QString::number(a_max)));
    QVERIFY2(alpha_max <= 18.0 * 1.01 && alpha_max >= 15.0, qPrintable(QString::number(alpha_max)));
    QVERIFY(reversed && turned_cw);
    // The robot's origin within 2.5 m × 1.5 m: a 0.3 m robot within ~3 m × 2 m.
    QVERIFY2(x_max - x_min <= 2.5 + 1e-9 && y_max - y_min <= 1.5 + 1e-9, "stays on a table");
  }

  void bumpy_drive_at_normal_speed() {
    const Run r = run(default_simulated_robot(), ideal(Scenario::bumpy));
    const double span = r.truth.back().t_s - r.truth.front().t_s;
    double v_max = 0;
    for (std::size_t i = 1; i < r.truth.size(); ++i)
      v_max = std::max(v_max, std::hypot(r.truth[i].pose.x_m - r.truth[i - 1].pose.x_m,
                                         r.truth[i].pose.y_m - r.truth[i - 1].pose.y_m) /
                                  (r.truth[i].t_s - r.truth[i - 1].t_s));
    qInfo("bumpy: %.1f s at up to %.2f m/s", span, v_max);
    QVERIFY2(span >= 30 && span < 40, qPrintable(QString::number(span)));
    QVERIFY2(v_max >= 0.35 && v_max <= 0.4 + 1e-6, qPrintable(QString::number(v_max)));
  }

  void bad_calibration_part_and_missing_file() {
    auto robot = parse_simulated_robot(R"({"format": "odomice-calibration", "version": 1, "mice": [
        {"device": {}, "position_m": [0, 0], "counts_per_m": [60000, 60000]}]})", "m.json");
    QVERIFY(!robot.ok());
    QVERIFY2(robot.error().message.find("mice[0].theta_rad") != std::string::npos, robot.error().message.c_str());
    auto missing = load_simulated_robot("/nonexistent/mice.json");
    QVERIFY(!missing.ok());
    QCOMPARE(missing.error().code, Errc::not_found);
    QVERIFY(missing.error().message.find("/nonexistent/mice.json") != std::string::npos);
  }

  void invalid_options_fail_in_read() {
    SimulationOptions o;
    o.push_speed_m_s = 0;
    o.scenario = Scenario::forward;
    auto source = make_simulator(default_simulated_robot(), o);
    Frame f[4];
    auto n = source->read(f);
    QVERIFY(!n.ok());
    QCOMPARE(n.error().code, Errc::invalid_argument);
    QVERIFY(n.error().message.find("push_speed_m_s") != std::string::npos);
    QVERIFY(!source->read(f).ok());  // and keeps failing
    auto empty = make_simulator(SimulatedRobot{}, SimulationOptions{});
    QVERIFY(!empty->read(f).ok());
    // Robots built in code are checked like the files.
    SimulatedRobot robot = default_simulated_robot();
    robot.mice[3].poll_hz = 0;
    auto zero_rate = make_simulator(robot, SimulationOptions{})->read(f);
    QVERIFY(!zero_rate.ok());
    QVERIFY2(zero_rate.error().message.find("mouse 3: poll_hz") != std::string::npos,
             zero_rate.error().message.c_str());
  }

  void scenario_names_round_trip() {
    for (Scenario s : {Scenario::forward, Scenario::lateral, Scenario::spin, Scenario::square,
                       Scenario::umbmark_cw, Scenario::umbmark_ccw, Scenario::arcs, Scenario::fast,
                       Scenario::bumpy}) {
      auto parsed = parse_scenario(to_string(s));
      QVERIFY(parsed.ok());
      QCOMPARE(*parsed, s);
    }
    QCOMPARE(std::string(to_string(Scenario::umbmark_cw)), std::string("umbmark-cw"));
    auto bad = parse_scenario("circle");
    QVERIFY(!bad.ok());
    QVERIFY(bad.error().message.find("circle") != std::string::npos);
  }

  void long_run_is_fast_and_lazy() {
    // 10 simulated minutes of 4 mice at 1 kHz: 2.4 M polls. Drained through
    // a fixed buffer (memory stays constant); the bench measures an hour.
    SimulatedRobot robot = default_simulated_robot();
    for (auto& m : robot.mice) m.poll_hz = 1000;
    SimulationOptions o;
    o.scenario = Scenario::arcs;
    o.duration_s = 600;
    auto source = make_simulator(robot, o);
    std::vector<Frame> buffer(4096);
    std::size_t frames = 0;
    QElapsedTimer timer;
    timer.start();
    for (;;) {
      auto n = source->read(buffer);
      QVERIFY(n.ok());
      if (*n == 0) break;
      frames += *n;
    }
    const double s = timer.nsecsElapsed() * 1e-9;
    qInfo("10 min of 4 mice at 1 kHz: %zu frames in %.3f s (%.1f M frames/s)", frames, s, frames / s * 1e-6);
    // Moving most of the time, every poll reports: > 80 % of 2.4 M polls.
    QVERIFY2(frames > 1'900'000, qPrintable(QString::number(frames)));
  }
};

QTEST_GUILESS_MAIN(TestSimulator)
#include "tst_simulator.moc"
