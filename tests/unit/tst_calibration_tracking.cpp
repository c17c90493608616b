// SPDX-License-Identifier: MIT
// Calibration rejects a maneuver in which a mouse lifted off or went past
// its tracking speed (issue "Mice that fail the way real mice fail", item 3),
// naming the mouse and the moment — and rejects no healthy one: a slow push
// in which a 125 Hz mouse reports only every ~100 ms, a USB stall whose held
// counts arrive in one report, a burst of reports stamped together.
// Frames here are made by hand from a rigid motion (no simulator faults).
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "odomice/calibration_issue.hpp"
#include "odomice/calibration_solver.hpp"

using namespace odomice;

namespace {

constexpr double kPi = std::numbers::pi;

struct HandMouse {
  MouseModel truth;
  double poll_hz = 125.0;
  double phase_s = 0.0;  // first poll after the motion's start
};

// A mouse off the surface: sends nothing, its motion meanwhile is lost.
struct Lift {
  std::size_t mouse = 0;
  double t_s = 0.0, duration_s = 0.0;  // from the motion's start
};

// A USB stall: no report for duration_s, then the held counts in one.
struct Stall {
  std::size_t mouse = 0;
  double t_s = 0.0, duration_s = 0.0;
};

// 4 mice at general mount angles, per-axis resolutions 0.6–2 % apart
// (as tst_calibration's), polled at mixed rates.
std::vector<HandMouse> hand_mice(std::vector<double> rates = {125, 500, 1000, 125}) {
  const double theta[] = {0.4, 2.1, -1.3, -2.8};
  const Vec2 pos[] = {{0.09, 0.12}, {-0.10, 0.11}, {-0.08, -0.13}, {0.11, -0.09}};
  const Vec2 c[] = {{64000, 65280}, {66300, 65000}, {63000, 63400}, {65500, 64300}};
  std::vector<HandMouse> v;
  for (std::size_t i = 0; i < rates.size(); ++i) {
    HandMouse m;
    m.truth.device = DeviceRef{"hand-" + std::to_string(i + 1), "hand mouse", ""};
    m.truth.theta_rad = theta[i];
    m.truth.position_m = pos[i];
    m.truth.counts_per_m = c[i];
    m.poll_hz = rates[i];
    m.phase_s = 0.37 * (double(i) + 1.0) / rates[i];
    v.push_back(m);
  }
  return v;
}

// One rigid motion of total twist `total` (metres, radians) over
// `duration_s`, trapezoidal speed with ramps of `ramp_s`: the progress
// p(t) in [0, 1]. Each mouse's counts are counts_for(p · (V + Ω·J·m)).
double progress(double t, double duration_s, double ramp_s) {
  const double v = 1.0 / (duration_s - ramp_s);  // cruise speed, progress per second
  const double a = v / ramp_s;
  if (t <= 0) return 0.0;
  if (t >= duration_s) return 1.0;
  if (t < ramp_s) return 0.5 * a * t * t;
  if (t > duration_s - ramp_s) return 1.0 - 0.5 * a * (duration_s - t) * (duration_s - t);
  return 0.5 * a * ramp_s * ramp_s + v * (t - ramp_s);
}

struct Motion {
  double vx_m = 0, vy_m = 0, omega_rad = 0;
  double duration_s = 5.5, ramp_s = 0.5;
};

std::vector<Frame> rigid_frames(const std::vector<HandMouse>& mice, const Motion& mo,
                                const std::vector<Lift>& lifts = {}, const std::vector<Stall>& stalls = {}) {
  constexpr double t0_s = 1.0;  // the motion starts here on the stream clock
  std::vector<Frame> frames;
  for (std::size_t i = 0; i < mice.size(); ++i) {
    const Vec2 p = mice[i].truth.position_m;
    const Vec2 whole{mo.vx_m - mo.omega_rad * p.y, mo.vy_m + mo.omega_rad * p.x};
    double sent_x = 0, sent_y = 0;
    std::optional<std::int64_t> held_since;
    for (double t = mice[i].phase_s; t < mo.duration_s + 0.1; t += 1.0 / mice[i].poll_hz) {
      const double s = progress(t, mo.duration_s, mo.ramp_s);
      const Vec2 c = mice[i].truth.counts_for(Vec2{s * whole.x, s * whole.y});
      const double cx = std::round(c.x), cy = std::round(c.y);
      const bool lifted = std::any_of(lifts.begin(), lifts.end(), [&](const Lift& l) {
        return l.mouse == i && t >= l.t_s && t < l.t_s + l.duration_s;
      });
      const bool stalled = std::any_of(stalls.begin(), stalls.end(), [&](const Stall& st) {
        return st.mouse == i && t >= st.t_s && t < st.t_s + st.duration_s;
      });
      if (lifted) {  // the motion in the air is lost
        sent_x = cx;
        sent_y = cy;
        continue;
      }
      if (stalled) continue;  // held: the next report carries it
      const auto dx = std::int32_t(cx - sent_x), dy = std::int32_t(cy - sent_y);
      if (dx == 0 && dy == 0) continue;
      frames.push_back(Frame{std::int64_t(std::llround((t0_s + t) * 1e6)), DeviceIndex(i), FrameKind::motion, dx, dy});
      sent_x = cx;
      sent_y = cy;
    }
  }
  std::stable_sort(frames.begin(), frames.end(), [](const Frame& a, const Frame& b) { return a.t_us < b.t_us; });
  return frames;
}

std::vector<int> identity(std::size_t k) {
  std::vector<int> v(k);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

Maneuver record(const std::vector<HandMouse>& mice, const std::vector<Frame>& frames, ManeuverKind kind,
                double value, const std::string& origin) {
  ManeuverRecorder rec(mice.size(), identity(mice.size()));
  for (const Frame& f : frames) rec.push(f);
  auto m = rec.finish(kind, value, origin);
  if (!m) qFatal("%s", m.error().message.c_str());
  return *m;
}

// The mice's nominal DPI as udev would give it (the mean of the axes).
CalibrationInput input_for(const std::vector<HandMouse>& mice) {
  CalibrationInput in;
  for (const HandMouse& m : mice) {
    in.mice.push_back(m.truth.device);
    in.mouse_dpi.push_back(int(std::lround(0.5 * (m.truth.counts_per_m.x + m.truth.counts_per_m.y) * 0.0254)));
  }
  return in;
}

Motion push(double distance_m = 0.55, double duration_s = 5.5, double ramp_s = 0.5) {
  return Motion{distance_m, 0, 0, duration_s, ramp_s};
}
Motion lateral(double distance_m = 0.55) { return Motion{0, distance_m, 0, 5.5, 0.5}; }
Motion spin(double turns = 1.0) { return Motion{0, 0, 2 * kPi * turns, 12.6, 1.0}; }

// The first frame's stamp of a hand-made maneuver, seconds on the stream clock.
double first_s(const std::vector<Frame>& frames) { return double(frames.front().t_us) * 1e-6; }

QString all_text(const std::vector<CalibrationIssue>& issues) {
  QString s;
  for (const auto& i : issues) s += QStringLiteral("%1: %2\n").arg(QString::fromLatin1(to_string(i.code)), QString::fromStdString(i.message));
  return s;
}

}  // namespace

class TestCalibrationTracking : public QObject {
  Q_OBJECT
 private slots:
  // A lift-off of 0.3 s in the middle of a push, at every poll rate: one
  // gap, for that mouse, at the moment it began (within a report period,
  // ±10 ms), with the counts it missed; the issue names mouse and moment.
  void lift_off_is_found_with_its_moment_data() {
    QTest::addColumn<int>("mouse");
    QTest::addColumn<double>("t_s");
    QTest::addColumn<double>("duration_s");
    QTest::newRow("125 Hz mouse 1, 0.3 s") << 0 << 2.0 << 0.3;
    QTest::newRow("500 Hz mouse 2, 0.3 s") << 1 << 3.1 << 0.3;
    QTest::newRow("1000 Hz mouse 3, 0.1 s") << 2 << 1.2 << 0.1;
    QTest::newRow("125 Hz mouse 4, during the ramp") << 3 << 0.2 << 0.2;
    QTest::newRow("125 Hz mouse 4, to the end") << 3 << 5.2 << 1.0;
  }
  void lift_off_is_found_with_its_moment() {
    QFETCH(int, mouse);
    QFETCH(double, t_s);
    QFETCH(double, duration_s);
    const auto mice = hand_mice();
    const auto frames = rigid_frames(mice, push(), {Lift{std::size_t(mouse), t_s, duration_s}});
    const Maneuver m = record(mice, frames, ManeuverKind::forward, 0.55, "fwd.yaml");
    QCOMPARE(m.gaps.size(), std::size_t(1));
    const TrackingGap& g = m.gaps.front();
    QCOMPARE(g.mouse, std::size_t(mouse));
    const double truth_s = 1.0 + t_s - first_s(frames);  // the lift on the maneuver's clock
    QVERIFY2(std::abs(g.begin_s - truth_s) < 0.010, qPrintable(QStringLiteral("%1 vs %2").arg(g.begin_s).arg(truth_s)));
    QVERIFY2(g.expected_counts - g.reported_counts > 8, qPrintable(QString::number(g.expected_counts)));

    const CalibrationInput in = input_for(mice);
    const auto issues = maneuver_tracking_issues(in, m);
    QCOMPARE(issues.size(), std::size_t(1));
    QCOMPARE(issues[0].code, CalibrationIssueCode::lifted_mouse);
    QVERIFY(issues[0].maneuver == ManeuverKind::forward);
    QVERIFY(issues[0].mouse == std::size_t(mouse));
    QVERIFY(issues[0].at_s && std::abs(*issues[0].at_s - truth_s) < 0.010);
    const QString text = QString::fromStdString(issues[0].message);
    const QString name = QStringLiteral("mouse %1 (hand-%1) lifted off at %2 s into the forward push")
                             .arg(mouse + 1)
                             .arg(g.begin_s, 0, 'f', 2);
    QVERIFY2(text.contains(name), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("mount height")), qPrintable(text));
  }

  // Healthy pushes are not rejected, however slow: at 0.2 mm/s a 125 Hz
  // mouse of 1600 dpi reports every ~80 ms, the 1000 Hz ones every few ms —
  // gaps of many report periods, but no count is missing. Nor is a quick
  // one (0.55 m in 1.5 s, 0.4 m/s), a lateral push or a spin.
  void healthy_maneuvers_have_no_gaps_data() {
    QTest::addColumn<double>("vx");
    QTest::addColumn<double>("vy");
    QTest::addColumn<double>("turns");
    QTest::addColumn<double>("duration_s");
    QTest::newRow("push 0.1 m/s") << 0.55 << 0.0 << 0.0 << 5.5;
    QTest::newRow("push 0.4 m/s") << 0.55 << 0.0 << 0.0 << 1.5;
    QTest::newRow("push 2 mm/s") << 0.02 << 0.0 << 0.0 << 10.0;
    QTest::newRow("push 0.2 mm/s") << 0.002 << 0.0 << 0.0 << 10.0;
    QTest::newRow("push 0.05 mm/s") << 0.0005 << 0.0 << 0.0 << 10.0;
    QTest::newRow("lateral") << 0.0 << 0.55 << 0.0 << 5.5;
    QTest::newRow("spin") << 0.0 << 0.0 << 1.0 << 12.6;
    QTest::newRow("slow spin") << 0.0 << 0.0 << 0.05 << 10.0;
  }
  void healthy_maneuvers_have_no_gaps() {
    QFETCH(double, vx);
    QFETCH(double, vy);
    QFETCH(double, turns);
    QFETCH(double, duration_s);
    const auto mice = hand_mice();
    const Motion mo{vx, vy, 2 * kPi * turns, duration_s, std::min(0.5, duration_s / 4)};
    const auto frames = rigid_frames(mice, mo);
    const ManeuverKind kind = turns != 0 ? ManeuverKind::spin : vy != 0 ? ManeuverKind::lateral : ManeuverKind::forward;
    const Maneuver m = record(mice, frames, kind, turns != 0 ? turns : vx + vy, "ok.yaml");
    QString gaps;
    for (const TrackingGap& g : m.gaps)
      gaps += QStringLiteral("mouse %1 at %2 s for %3 s: %4 of %5 counts\n")
                  .arg(g.mouse + 1).arg(g.begin_s).arg(g.duration_s).arg(g.reported_counts).arg(g.expected_counts);
    QVERIFY2(m.gaps.empty(), qPrintable(gaps));
    QVERIFY2(maneuver_tracking_issues(input_for(mice), m).empty(), qPrintable(all_text(maneuver_tracking_issues(input_for(mice), m))));
  }

  // The slow push does have the long silences the rule looks at: the test
  // above passes because counts are compared, not because there are none.
  void slow_push_has_long_silences() {
    const auto mice = hand_mice();
    const auto frames = rigid_frames(mice, Motion{0.002, 0, 0, 10.0, 0.5});
    double longest_s = 0;
    std::int64_t last = -1;
    for (const Frame& f : frames) {
      if (f.device != 0) continue;
      if (last >= 0) longest_s = std::max(longest_s, double(f.t_us - last) * 1e-6);
      last = f.t_us;
    }
    QVERIFY2(longest_s > 0.08, qPrintable(QString::number(longest_s)));  // over 10 periods of 125 Hz
  }

  // A USB stall of 60 ms on a 1000 Hz mouse: silent longer than 50 ms, but
  // the held counts come in its next report: nothing missing, no gap. A
  // burst — five reports stamped within 1 ms after the stall — is not
  // over-speed either (counts over at least five report periods).
  void usb_stall_is_not_a_lift_off() {
    auto mice = hand_mice();
    std::vector<Frame> frames = rigid_frames(mice, push(), {}, {Stall{2, 2.0, 0.06}});
    const Maneuver m = record(mice, frames, ManeuverKind::forward, 0.55, "stall.yaml");
    QVERIFY(m.gaps.empty());
    QVERIFY(maneuver_tracking_issues(input_for(mice), m).empty());
    // The burst: mouse 3's reports of 2.00–2.06 s (each its 1 ms of counts)
    // all stamped at 2.06 s + k µs.
    std::vector<Frame> burst = rigid_frames(mice, push());
    std::int64_t k = 0;
    for (Frame& f : burst)
      if (f.device == 2 && f.t_us >= 3'000'000 && f.t_us < 3'060'000) f.t_us = 3'060'000 + 10 * k++;
    std::stable_sort(burst.begin(), burst.end(), [](const Frame& a, const Frame& b) { return a.t_us < b.t_us; });
    QVERIFY(k > 50);
    const Maneuver b = record(mice, burst, ManeuverKind::forward, 0.55, "burst.yaml");
    QVERIFY2(maneuver_tracking_issues(input_for(mice), b).empty(), qPrintable(all_text(maneuver_tracking_issues(input_for(mice), b))));
  }

  // Its own speed above its limit over five reports is over-speed, naming
  // the mouse, the moment the push got that fast, the speed and the limit;
  // the limit is the previous calibration's max_speed_mps where it has
  // one (kDefaultMaxSensorSpeedMps = 0.7 m/s else).
  void own_speed_over_the_limit() {
    const auto mice = hand_mice();
    // 0.55 m in 0.75 s with 0.1 s ramps: cruise at 0.85 m/s from 0.1 s.
    const auto frames = rigid_frames(mice, push(0.55, 0.75, 0.1));
    const Maneuver m = record(mice, frames, ManeuverKind::forward, 0.55, "fast.yaml");
    QVERIFY(m.gaps.empty());
    CalibrationInput in = input_for(mice);
    auto issues = maneuver_tracking_issues(in, m);
    QCOMPARE(issues.size(), mice.size());  // every mouse: default limit 0.7 m/s
    for (const CalibrationIssue& i : issues) {
      QCOMPARE(i.code, CalibrationIssueCode::over_speed_mouse);
      QVERIFY(i.at_s && *i.at_s < 0.2);  // 0.7 m/s is reached at 0.08 s (step of 0.1 s)
      const QString text = QString::fromStdString(i.message);
      QVERIFY2(text.contains(QStringLiteral("went faster than it can track")) &&
                   text.contains(QStringLiteral("limit of 0.70 m/s")) && text.contains(QStringLiteral("drive slower")),
               qPrintable(text));
      // The speed it reached, by its nominal resolution (the mean of its axes, 1–2 % apart).
      const QString speed = text.section(QStringLiteral("up to "), 1).section(QStringLiteral(" m/s"), 0, 0);
      QVERIFY2(std::abs(speed.toDouble() - 0.55 / 0.65) < 0.02, qPrintable(text));
    }
    // A previous calibration: mice 1, 2, 4 track up to 1.5 m/s, mouse 3 to
    // 0.5 m/s; only mouse 3 is over, named by its port.
    Calibration previous;
    for (const HandMouse& h : mice) previous.mice.push_back(h.truth);
    for (MouseModel& pm : previous.mice) pm.max_speed_mps = 1.5;
    previous.mice[2].max_speed_mps = 0.5;
    in.reference = previous;
    issues = maneuver_tracking_issues(in, m);
    QCOMPARE(issues.size(), std::size_t(1));
    QVERIFY(issues[0].mouse == std::size_t(2));
    QVERIFY2(QString::fromStdString(issues[0].message).contains(QStringLiteral("mouse 3 (hand-3) went faster")),
             issues[0].message.c_str());
    QVERIFY2(QString::fromStdString(issues[0].message).contains(QStringLiteral("limit of 0.50 m/s")), issues[0].message.c_str());
    // Just under the limit: nothing (0.55 m in 1.0 s: cruise 0.61 m/s).
    in.reference.reset();
    const Maneuver under = record(mice, rigid_frames(mice, push(0.55, 1.0, 0.1)), ManeuverKind::forward, 0.55, "ok.yaml");
    QVERIFY2(maneuver_tracking_issues(in, under).empty(), qPrintable(all_text(maneuver_tracking_issues(in, under))));
  }

  // A sensor past its limit sends nothing (the simulator's model, and many
  // real ones): a silence while the others move it faster than its limit is
  // over-speed ("lost track"), not a lift-off.
  void silence_above_the_limit_is_over_speed() {
    const auto mice = hand_mice();
    Calibration previous;
    for (const HandMouse& h : mice) previous.mice.push_back(h.truth);
    for (MouseModel& pm : previous.mice) pm.max_speed_mps = 1.5;
    previous.mice[1].max_speed_mps = 0.28;
    // 0.55 m in 2 s, ramps 0.25 s: cruise 0.31 m/s; mouse 2 loses track
    // from 0.2 s (0.25 m/s, before its own counts show 0.28) to 1.8 s.
    const auto frames = rigid_frames(mice, push(0.55, 2.0, 0.25), {Lift{1, 0.2, 1.6}});
    const Maneuver m = record(mice, frames, ManeuverKind::forward, 0.55, "fast.yaml");
    CalibrationInput in = input_for(mice);
    in.reference = previous;
    const auto issues = maneuver_tracking_issues(in, m);
    QCOMPARE(issues.size(), std::size_t(1));
    QCOMPARE(issues[0].code, CalibrationIssueCode::over_speed_mouse);
    const QString text = QString::fromStdString(issues[0].message);
    QVERIFY2(text.contains(QStringLiteral("mouse 2 (hand-2) lost track at")) && text.contains(QStringLiteral("0.31 m/s")) &&
                 text.contains(QStringLiteral("limit of 0.28 m/s")),
             qPrintable(text));
    QVERIFY(issues[0].at_s && std::abs(*issues[0].at_s - (1.2 - first_s(frames))) < 0.010);
  }

  // The solver: a lifted mouse in the only forward push (or spin) fails the
  // solve with that issue (a solve error naming mouse and moment); in a
  // lateral push the calibration is made without it (c_x = c_y then), with
  // a warning, its residual marked unused; with a second, healthy forward
  // push the lifted one is left out and the solve goes on.
  void solver_rejects_the_maneuver() {
    const auto mice = hand_mice();
    const CalibrationInput base = input_for(mice);
    const Maneuver fwd = record(mice, rigid_frames(mice, push()), ManeuverKind::forward, 0.55, "fwd.yaml");
    const Maneuver fwd_lifted =
        record(mice, rigid_frames(mice, push(), {Lift{1, 2.0, 0.3}}), ManeuverKind::forward, 0.55, "fwd-lifted.yaml");
    const Maneuver lat = record(mice, rigid_frames(mice, lateral()), ManeuverKind::lateral, 0.55, "lat.yaml");
    const Maneuver lat_lifted =
        record(mice, rigid_frames(mice, lateral(), {Lift{3, 3.0, 0.4}}), ManeuverKind::lateral, 0.55, "lat-lifted.yaml");
    const Maneuver sp = record(mice, rigid_frames(mice, spin()), ManeuverKind::spin, 1.0, "spin.yaml");
    const Maneuver sp_lifted =
        record(mice, rigid_frames(mice, spin(), {Lift{0, 6.0, 0.3}}), ManeuverKind::spin, 1.0, "spin-lifted.yaml");

    CalibrationInput in = base;
    in.maneuvers = {fwd, lat, sp};
    auto clean = solve_calibration(in);
    QVERIFY2(clean.ok(), clean.ok() ? "" : clean.error().message.c_str());
    for (const auto& r : clean->residuals) QVERIFY(r.used);
    QVERIFY(!clean->axes_tied);

    in.maneuvers = {fwd_lifted, lat, sp};
    auto issue = check_calibration_input(in);
    QVERIFY(issue);
    QCOMPARE(issue->code, CalibrationIssueCode::lifted_in_required);
    QVERIFY(is_solve_error(issue->code));
    QVERIFY(issue->maneuver == ManeuverKind::forward);
    QVERIFY(issue->mouse == std::size_t(1));
    QVERIFY2(QString::fromStdString(issue->message).contains(QStringLiteral("fwd-lifted.yaml: mouse 2 (hand-2) lifted off at")),
             issue->message.c_str());
    auto r = solve_calibration(in);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, Errc::invalid_argument);
    QCOMPARE(r.error().message, issue->message);

    in.maneuvers = {fwd, lat, sp_lifted};
    issue = check_calibration_input(in);
    QVERIFY(issue && issue->code == CalibrationIssueCode::lifted_in_required && issue->maneuver == ManeuverKind::spin);
    QVERIFY2(QString::fromStdString(issue->message).contains(QStringLiteral("mouse 1 (hand-1) lifted off at")), issue->message.c_str());

    in.maneuvers = {fwd, lat_lifted, sp};
    QVERIFY(!check_calibration_input(in));
    r = solve_calibration(in);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
    QVERIFY(r->axes_tied);  // the lateral push was the only one: not used
    QVERIFY(!r->residuals[1].used);
    QVERIFY(r->residuals[0].used && r->residuals[2].used);
    const auto w = std::find_if(r->warnings.begin(), r->warnings.end(),
                                [](const CalibrationIssue& i) { return i.code == CalibrationIssueCode::lifted_mouse; });
    QVERIFY2(w != r->warnings.end(), qPrintable(all_text(r->warnings)));
    QVERIFY(w->maneuver == ManeuverKind::lateral && w->mouse == std::size_t(3));
    QVERIFY2(QString::fromStdString(w->message).contains(QStringLiteral("mouse 4 (hand-4) lifted off")) &&
                 QString::fromStdString(w->message).contains(QStringLiteral("this lateral push is not used")),
             w->message.c_str());
    // The result is the one without that lateral push at all.
    in.maneuvers = {fwd, sp};
    auto without = solve_calibration(in);
    QVERIFY(without.ok());
    for (std::size_t i = 0; i < mice.size(); ++i) {
      QCOMPARE(r->calibration.mice[i].theta_rad, without->calibration.mice[i].theta_rad);
      QCOMPARE(r->calibration.mice[i].counts_per_m.x, without->calibration.mice[i].counts_per_m.x);
    }

    in.maneuvers = {fwd_lifted, fwd, lat, sp};
    QVERIFY(!check_calibration_input(in));
    r = solve_calibration(in);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
    QVERIFY(!r->residuals[0].used && r->residuals[1].used);
    QVERIFY(std::any_of(r->warnings.begin(), r->warnings.end(), [](const CalibrationIssue& i) {
      return i.code == CalibrationIssueCode::lifted_mouse && i.maneuver == ManeuverKind::forward;
    }));
  }

  // Over-speed in the only forward push is its own solve error.
  void over_speed_in_the_forward_push_fails_the_solve() {
    const auto mice = hand_mice();
    CalibrationInput in = input_for(mice);
    in.maneuvers = {record(mice, rigid_frames(mice, push(0.55, 0.75, 0.1)), ManeuverKind::forward, 0.55, "fast.yaml"),
                    record(mice, rigid_frames(mice, spin()), ManeuverKind::spin, 1.0, "spin.yaml")};
    const auto issue = check_calibration_input(in);
    QVERIFY(issue);
    QCOMPARE(issue->code, CalibrationIssueCode::over_speed_in_required);
    QVERIFY(is_solve_error(issue->code));
    QVERIFY2(QString::fromStdString(issue->message).contains(QStringLiteral("without a usable forward push nothing can be calibrated")),
             issue->message.c_str());
  }
};

QTEST_GUILESS_MAIN(TestCalibrationTracking)
#include "tst_calibration_tracking.moc"
