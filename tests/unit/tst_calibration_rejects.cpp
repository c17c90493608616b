// Calibration's lift-off and over-speed rejection against the simulator:
// healthy maneuvers of every kind over many seeds are never rejected (false
// rejections counted, 0 allowed), at the default speeds and slow ones.
// (Issue "Mice that fail the way real mice fail", item 3; the hand-made
// cases are in tst_calibration_tracking.)
#include <QTest>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "all_frames.hpp"
#include "odomice/calibration_issue.hpp"
#include "odomice/calibration_solver.hpp"
#include "odomice/simulator.hpp"

using namespace odomice;

namespace {

SimulatedRobot robot_from(const char* file) {
  auto r = load_simulated_robot(std::string(ODOMICE_RESOURCES_DIR "/mice/") + file);
  if (!r) qFatal("%s", r.error().message.c_str());
  return *r;
}

std::vector<int> identity(std::size_t k) {
  std::vector<int> v(k);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

ManeuverKind kind_of(Scenario s) {
  switch (s) {
    case Scenario::forward: return ManeuverKind::forward;
    case Scenario::lateral: return ManeuverKind::lateral;
    case Scenario::spin: return ManeuverKind::spin;
    default: return ManeuverKind::drive;
  }
}

// The longest silence between two reports of one mouse in `frames`, s.
double longest_silence_s(const std::vector<Frame>& frames, std::size_t mice) {
  std::vector<std::int64_t> last(mice, -1);
  double longest = 0.0;
  for (const Frame& f : frames) {
    if (f.kind != FrameKind::motion) continue;
    if (last[f.device] >= 0) longest = std::max(longest, double(f.t_us - last[f.device]) * 1e-6);
    last[f.device] = f.t_us;
  }
  return longest;
}

Maneuver record(const SimulatedRobot& robot, const SimulationOptions& o, double* longest_s = nullptr) {
  const auto sim = odomice::test::simulate_all(robot, o);
  if (longest_s) *longest_s = std::max(*longest_s, longest_silence_s(sim.frames, robot.mice.size()));
  ManeuverRecorder rec(robot.mice.size(), identity(robot.mice.size()));
  for (const Frame& f : sim.frames) rec.push(f);
  const double value = o.scenario == Scenario::spin ? o.turns : o.distance_m;
  auto m = rec.finish(kind_of(o.scenario), value, to_string(o.scenario));
  if (!m) qFatal("%s", m.error().message.c_str());
  return *m;
}

// What `odomice calibrate` and the wizard know of simulated mice: udev's
// nominal DPI (the simulated devices report the mean of the axes).
CalibrationInput input_for(const SimulatedRobot& robot) {
  CalibrationInput in;
  const auto devices = make_simulator(robot, SimulationOptions{})->devices();
  for (const DeviceInfo& d : devices) {
    in.mice.push_back(DeviceRef{d.port, d.name, d.node});
    in.mouse_dpi.push_back(d.mouse_dpi);
  }
  return in;
}

}  // namespace

class TestCalibrationRejects : public QObject {
  Q_OBJECT
 private slots:
  // 10 seeds × every maneuver kind (and a square drive, which stops and
  // turns in place) × two robots, at the default speeds and crawling
  // (0.2 mm/s pushes, 0.002 rad/s spins): no maneuver is rejected.
  void healthy_maneuvers_are_never_rejected_data() {
    QTest::addColumn<QString>("mice");
    QTest::addColumn<bool>("slow");
    QTest::newRow("default robot") << QStringLiteral("default.json") << false;
    QTest::newRow("default robot, slow") << QStringLiteral("default.json") << true;
    QTest::newRow("three mice, 125 Hz") << QStringLiteral("three-ideal-125hz.json") << false;
  }
  void healthy_maneuvers_are_never_rejected() {
    QFETCH(QString, mice);
    QFETCH(bool, slow);
    const SimulatedRobot robot = robot_from(mice.toLatin1().constData());
    const CalibrationInput in = input_for(robot);
    int maneuvers = 0, rejected = 0;
    double longest_s = 0.0;
    QString why;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      for (Scenario s : {Scenario::forward, Scenario::lateral, Scenario::spin, Scenario::arcs, Scenario::square}) {
        if (slow && (s == Scenario::arcs || s == Scenario::square)) continue;
        SimulationOptions o;
        o.scenario = s;
        o.seed = seed;
        if (slow) {  // a 125 Hz mouse then reports every ~80 ms (13 counts/s), the others as rarely
          o.distance_m = 0.005;
          o.push_speed_m_s = 0.0002;
          o.turns = 0.005;
          o.spin_rate_rad_s = 0.002;
        }
        const Maneuver m = record(robot, o, &longest_s);
        const auto issues = maneuver_tracking_issues(in, m);
        ++maneuvers;
        if (!issues.empty()) {
          ++rejected;
          why += QStringLiteral("seed %1: %2\n").arg(seed).arg(QString::fromStdString(issues.front().message));
        }
      }
    }
    qInfo("%s: %d of %d healthy maneuvers rejected; longest silence of a mouse %.0f ms", qPrintable(mice), rejected,
          maneuvers, longest_s * 1e3);
    QVERIFY2(rejected == 0, qPrintable(why));
    // Crawling, the silences the rule looks at do occur (over 10 periods of
    // 125 Hz): they pass because counts are compared, not for want of them.
    if (slow) QVERIFY2(longest_s > 0.08, qPrintable(QString::number(longest_s)));
  }
};

QTEST_GUILESS_MAIN(TestCalibrationRejects)
#include "tst_calibration_rejects.moc"
