// SPDX-License-Identifier: MIT
// Faults a competition day brings (issue "Reliability"), each with its
// outcome asserted: recordings with timestamps going backwards, duplicated
// frames, a declared but silent device, 8 mice; one mouse sending ±32767 per
// frame while the others track; bad calibrations rejected naming the field;
// `odomice calibrate -o` stopped by RLIMIT_FSIZE keeping the previous file;
// and a determinism soak of the simulator at 4 mice × 1 kHz.
//
// Hand-made recordings drive a robot straight ahead: mice with θ = 0 and
// 10,000 counts/m, reports 8 ms apart (125 Hz) of up to REL_Y −20 = 2 mm
// forward (0.25 m/s). Every count reaches the estimator, so the final pose
// must be the pushed distance; see each test for its tolerance.
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "all_frames.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/estimator.hpp"
#include "odomice/log.hpp"
#include "odomice/recording.hpp"
#include "odomice/simulator.hpp"
#include "peak_memory.hpp"

using namespace odomice;

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Collects the core's warnings while alive.
class Warnings {
 public:
  Warnings() {
    set_log_handler([this](LogLevel level, std::string_view m) {
      std::lock_guard lock(mutex_);
      if (level == LogLevel::warning) text_ += std::string(m) + "\n";
    });
  }
  ~Warnings() { set_log_handler({}); }
  std::string text() {
    std::lock_guard lock(mutex_);
    return text_;
  }

 private:
  std::mutex mutex_;
  std::string text_;
};

using Read = odomice::test::AllFrames;
using odomice::test::read_recording;

// One device of a hand-made libinput recording.
struct HandDevice {
  std::string port;
  std::vector<std::string> frames;  // each: the event lines of one "- evdev:" entry
};

std::string event_line(std::int64_t t_us, int type, int code, int value) {
  char b[96];
  std::snprintf(b, sizeof b, "    - [%3lld, %6lld, %3d, %3d, %7d]\n", static_cast<long long>(t_us / 1'000'000),
                static_cast<long long>(t_us % 1'000'000), type, code, value);
  return b;
}

std::string motion_frame(std::int64_t t_us, int dx, int dy) {
  std::string s;
  if (dx) s += event_line(t_us, 2, 0, dx);
  if (dy) s += event_line(t_us, 2, 1, dy);
  return s + event_line(t_us, 0, 0, 0);
}

std::string libinput_yaml(const std::vector<HandDevice>& devices) {
  std::string s = "# libinput record\nversion: 1\nndevices: " + std::to_string(devices.size()) +
                  "\nlibinput:\n  version: \"1.22.1\"\ndevices:\n";
  for (std::size_t i = 0; i < devices.size(); ++i) {
    s += "- node: /dev/input/event" + std::to_string(10 + i) + "\n  evdev:\n    name: \"Mouse " +
         std::to_string(i) + "\"\n    id: [3, 1133, 49271, 273]\n    phys: \"" + devices[i].port +
         "/input0\"\n";
    if (devices[i].frames.empty()) {
      s += "  events: []\n";
      continue;
    }
    s += "  events:\n";
    for (const auto& f : devices[i].frames) s += "  - evdev:\n" + f;
  }
  return s;
}

// Counts of report k of an n-report push: REL_Y −20 (2 mm at 10,000
// counts/m, 0.25 m/s at 8 ms), ramped up over the first 10 reports and down
// over the last 10 (2, 4, … 20 counts: 3 m/s², a brisk but physical start —
// a robot cannot jump to speed, and the estimator widens its threshold where
// the count rate jumps inside a report).
int push_counts(int k, int n) { return -2 * std::min({10, k + 1, n - k}); }

std::int64_t push_total(int n) {
  std::int64_t s = 0;
  for (int k = 0; k < n; ++k) s += push_counts(k, n);
  return s;
}

// A straight push: `n` reports 8 ms apart from 1 s, with `phase_us` per
// mouse so the mice are not simultaneous.
std::vector<std::string> push_frames(int n, std::int64_t phase_us) {
  std::vector<std::string> f;
  for (int k = 0; k < n; ++k) f.push_back(motion_frame(1'000'000 + phase_us + k * 8000, 0, push_counts(k, n)));
  return f;
}

Calibration straight_mice(std::size_t k) {
  Calibration cal;
  const Vec2 pos[] = {{0.1, 0.1}, {0.1, -0.1}, {-0.1, 0.0}, {-0.1, 0.12}, {0.0, 0.15}, {0.0, -0.15}, {0.15, 0.0}, {-0.15, -0.1}};
  for (std::size_t i = 0; i < k; ++i) {
    MouseModel m;
    m.device.port = "usb-0000:00:14.0-" + std::to_string(i + 1);
    m.position_m = pos[i];
    m.counts_per_m = {10000.0, 10000.0};
    cal.mice.push_back(m);
  }
  return cal;
}

std::vector<HandDevice> straight_devices(std::size_t k, int n) {
  std::vector<HandDevice> d;
  for (std::size_t i = 0; i < k; ++i)
    d.push_back({"usb-0000:00:14.0-" + std::to_string(i + 1), push_frames(n, 1000 * static_cast<std::int64_t>(i))});
  return d;
}

struct Tracked {
  std::vector<Pose2> poses;
  std::vector<double> times_s;
  std::vector<std::vector<MouseHealth>> health;
  std::vector<std::vector<std::uint8_t>> outlier;
  std::vector<std::vector<double>> residual_m;
  bool all_finite = true;
  Pose2 final_pose;
};

Tracked track(const Calibration& cal, const std::vector<DeviceInfo>& devices, const std::vector<Frame>& frames) {
  Tracked t;
  auto map = match_devices(cal, devices);
  if (!map) qFatal("match_devices: %s", map.error().message.c_str());
  Estimator est(cal.mice, *map);
  const auto on_step = [&t](const Step& s) {
    t.poses.push_back(s.pose);
    t.times_s.push_back(s.t_s);
    t.health.push_back(s.health);
    t.outlier.push_back(s.outlier);
    t.residual_m.push_back(s.residual_m);
    if (!std::isfinite(s.pose.x_m) || !std::isfinite(s.pose.y_m) || !std::isfinite(s.pose.phi_rad) ||
        !std::isfinite(s.twist.vx_m) || !std::isfinite(s.twist.vy_m) || !std::isfinite(s.twist.omega_rad))
      t.all_finite = false;
    for (double r : s.residual_m)
      if (!std::isfinite(r)) t.all_finite = false;
  };
  for (const Frame& f : frames) est.push(f, on_step);
  est.finish(on_step);
  t.final_pose = est.pose();
  return t;
}

std::int64_t sum_dy(const std::vector<Frame>& frames, DeviceIndex device) {
  std::int64_t s = 0;
  for (const Frame& f : frames)
    if (f.device == device && f.kind == FrameKind::motion) s += f.dy;
  return s;
}

std::size_t motion_frames(const std::vector<Frame>& frames, DeviceIndex device) {
  std::size_t n = 0;
  for (const Frame& f : frames) n += f.device == device && f.kind == FrameKind::motion;
  return n;
}

bool time_ordered(const std::vector<Frame>& frames) {
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (frames[i].t_us < frames[i - 1].t_us) return false;
  return true;
}

struct Run {
  int exit_code = -1;
  bool crashed = false;
  QByteArray out, err;
};

Run run(const QString& program, const QStringList& args) {
  QProcess p;
  p.start(program, args);
  Run r;
  if (!p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished();
    r.err = "timed out";
    return r;
  }
  r.crashed = p.exitStatus() != QProcess::NormalExit;
  r.exit_code = p.exitCode();
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

Run odomice_cli(const QStringList& args) { return run(QStringLiteral(ODOMICE_CLI), args); }

}  // namespace

class TestFaults : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::string path(const char* name) const { return dir_.filePath(QLatin1String(name)).toStdString(); }

 private slots:
  // ---- recordings -----------------------------------------------------------

  void timestamps_going_backwards_are_clamped_with_a_warning() {
    // Mouse 1's 51st report is stamped 20 ms before its 50th (a clock
    // stepped back): the reader clamps it to the previous stamp and warns
    // once; no count is lost, so the push still ends where it did.
    auto devs = straight_devices(3, 150);
    const double distance_m = -push_total(150) / 1e4;
    devs[1].frames[50] = motion_frame(1'000'000 + 1000 + 49 * 8000 - 20000, 0, -20);
    const std::string rec = path("backwards.yaml");
    write_text(rec, libinput_yaml(devs));
    Warnings warnings;
    const Read r = read_recording(rec);
    QVERIFY2(r.error.empty(), r.error.c_str());
    QVERIFY2(warnings.text().find("backwards.yaml:") != std::string::npos &&
                 warnings.text().find("go backwards") != std::string::npos,
             warnings.text().c_str());
    QVERIFY(time_ordered(r.frames));
    for (DeviceIndex d = 0; d < 3; ++d) {
      QCOMPARE(motion_frames(r.frames, d), std::size_t(150));
      QCOMPARE(sum_dy(r.frames, d), push_total(150));
    }
    const Tracked t = track(straight_mice(3), r.devices, r.frames);
    QVERIFY(t.all_finite);
    // Tolerance 1 mm / 5 mrad: the clamped report lands 8 ms early in mouse
    // 1's timeline, 2 mm of its counts move into a neighbouring step; the
    // other mice out-vote it there (flagged) or its 2 mm pull the fit by
    // ≤ 2/3 mm; the total of counts is exact.
    QVERIFY2(std::abs(t.final_pose.x_m - distance_m) < 1e-3 && std::abs(t.final_pose.y_m) < 1e-3 &&
                 std::abs(t.final_pose.phi_rad) < 5e-3,
             qPrintable(QStringLiteral("%1 %2 %3").arg(t.final_pose.x_m).arg(t.final_pose.y_m).arg(t.final_pose.phi_rad)));
  }

  void duplicated_frames_are_read_and_stay_finite() {
    // Mouse 0's 40th report appears twice (a file spliced by hand): both are
    // read — a reader cannot tell a copy from a second report in the same
    // microsecond — so mouse 0 sums 151 × 20 counts. Two frames with one
    // stamp must not break time alignment (a zero-length report interval).
    auto devs = straight_devices(3, 150);
    const double distance_m = -push_total(150) / 1e4;
    devs[0].frames.insert(devs[0].frames.begin() + 40, devs[0].frames[40]);
    const std::string rec = path("duplicated.yaml");
    write_text(rec, libinput_yaml(devs));
    const Read r = read_recording(rec);
    QVERIFY2(r.error.empty(), r.error.c_str());
    QVERIFY(time_ordered(r.frames));
    QCOMPARE(motion_frames(r.frames, 0), std::size_t(151));
    QCOMPARE(sum_dy(r.frames, 0), push_total(150) - 20);
    const Tracked t = track(straight_mice(3), r.devices, r.frames);
    QVERIFY(t.all_finite);
    // The extra 2 mm of one mouse out of 3 moves the fit by at most 2/3 mm
    // (less when the step is an outlier and mouse 0 is left out) and turns
    // it by at most 2 mm over the mice's 0.2 m baseline = 10 mrad.
    QVERIFY2(std::abs(t.final_pose.x_m - distance_m) < 0.7e-3 && std::abs(t.final_pose.phi_rad) < 10e-3,
             qPrintable(QStringLiteral("%1 %2").arg(t.final_pose.x_m).arg(t.final_pose.phi_rad)));
  }

  void declared_but_silent_device_is_flagged_silent() {
    // Four devices declared, the 4th never reports (events: []): it is a
    // listed device with no frames; while the others move it is flagged
    // silent (after kSilentAfterS) and the three others give the push.
    auto devs = straight_devices(4, 150);
    const double distance_m = -push_total(150) / 1e4;
    devs[3].frames.clear();
    const std::string rec = path("silent.yaml");
    write_text(rec, libinput_yaml(devs));
    const Read r = read_recording(rec);
    QVERIFY2(r.error.empty(), r.error.c_str());
    QCOMPARE(r.devices.size(), std::size_t(4));
    QCOMPARE(motion_frames(r.frames, 3), std::size_t(0));
    const Tracked t = track(straight_mice(4), r.devices, r.frames);
    QVERIFY(t.all_finite);
    // 0.3 s of silence at 0.25 m/s is 75 mm = 750 counts ≫ kSilentCounts:
    // from 0.35 s on (one step of margin) every moving step says silent.
    std::size_t late = 0, silent = 0;
    for (std::size_t s = 35; s + 5 < t.health.size(); ++s) {
      ++late;
      silent += t.health[s][3] == MouseHealth::silent;
    }
    QVERIFY2(late > 50 && silent == late, qPrintable(QStringLiteral("%1 of %2").arg(silent).arg(late)));
    // Until then the silent mouse is an outlier (0 against up to 2 mm per
    // 8 ms), rejected by leave-one-out — except in the first steps of the
    // ramp, where the motion per step (0.2–0.5 mm) is within the
    // quantisation part of the threshold (3 counts = 0.3 mm). There its 0
    // pulls the fit: V by ≤ 0.3 mm / 4 mice, Ω by ≤ 0.3 mm · 0.09 m /
    // Σ|a|² (0.0708 m²) = 0.38 mrad per step; 2–3 such steps give the
    // bounds 0.3 mm in x, 1.5 mrad in heading, and 0.5 mm in y (that heading
    // over the 0.28 m push).
    QVERIFY2(std::abs(t.final_pose.x_m - distance_m) < 0.3e-3 && std::abs(t.final_pose.y_m) < 0.5e-3 &&
                 std::abs(t.final_pose.phi_rad) < 1.5e-3,
             qPrintable(QStringLiteral("%1 (of %2) %3 %4").arg(t.final_pose.x_m).arg(distance_m).arg(t.final_pose.y_m).arg(t.final_pose.phi_rad)));
  }

  void eight_mice_round_trip_and_track() {
    // The simulator with 8 mice (the default robot's 4 and 4 more around
    // them) → RecordingWriter → the reader: the same frames come back, and
    // tracking them ends where the simulator's truth ends.
    SimulatedRobot robot = default_simulated_robot();
    const std::size_t base = robot.mice.size();
    for (std::size_t i = 0; i < base && robot.mice.size() < 8; ++i) {
      SimulatedMouse m = robot.mice[i];
      m.truth.position_m = {-m.truth.position_m.y * 1.2, m.truth.position_m.x * 1.2};
      m.truth.theta_rad = m.truth.theta_rad + 0.5;
      m.truth.device = {};
      robot.mice.push_back(m);
    }
    while (robot.mice.size() < 8) robot.mice.push_back(robot.mice[robot.mice.size() - base]);
    QCOMPARE(robot.mice.size(), std::size_t(8));
    for (std::size_t i = 0; i < 8; ++i) robot.mice[i].truth.device = {};  // sim-1..sim-8
    SimulationOptions opt;
    opt.scenario = Scenario::arcs;
    opt.seed = 8;
    opt.duration_s = 10.0;
    auto sim = make_simulator(robot, opt);
    const auto devices = sim->devices();
    QCOMPARE(devices.size(), std::size_t(8));
    std::vector<Frame> frames;
    std::vector<Frame> buf(1024);
    for (;;) {
      auto n = sim->read(buf);
      QVERIFY2(n.ok(), n.ok() ? "" : n.error().message.c_str());
      if (*n == 0) break;
      frames.insert(frames.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(*n));
    }
    const std::string rec = path("eight.yaml");
    {
      auto w = RecordingWriter::create(rec, devices);
      QVERIFY(w.ok());
      for (const Frame& f : frames) QVERIFY((*w)->write(f).ok());
      QVERIFY((*w)->close().ok());
    }
    const Read r = read_recording(rec);
    QVERIFY2(r.error.empty(), r.error.c_str());
    QCOMPARE(r.devices.size(), std::size_t(8));
    QCOMPARE(r.frames.size(), frames.size());
    QVERIFY(r.frames == frames);
    const Calibration cal = calibration_of(robot);
    const Tracked t = track(cal, r.devices, r.frames);
    QVERIFY(t.all_finite);
    const auto truth = sim->truth();
    QVERIFY(!truth.empty());
    const Pose2 end = truth.back().pose;
    const double err = std::hypot(t.final_pose.x_m - end.x_m, t.final_pose.y_m - end.y_m);
    // About 2 m of arcs with count noise 0.5 mm/√m per mouse: 8 mice average
    // it down; the 4 mice of tst_tracking_accuracy end within a few mm, so
    // 5 mm means the 8-mouse path works (a lost or mis-matched mouse is cm).
    QVERIFY2(err < 5e-3, qPrintable(QString::number(err)));
  }

  void extreme_counts_from_one_mouse_are_flagged_and_the_others_track_data() {
    QTest::addColumn<int>("bad");          // which mouse goes wild
    QTest::addColumn<bool>("alternating");  // sign flips every report
    // The default robot's mice poll at 125 / 500 / 1000 / 500 Hz.
    QTest::newRow("mouse 2 (1 kHz) +32767") << 2 << false;
    QTest::newRow("mouse 0 (125 Hz) +32767") << 0 << false;
    QTest::newRow("mouse 0 (125 Hz) ±32767 alternating") << 0 << true;
    QTest::newRow("mouse 2 (1 kHz) ±32767 alternating") << 2 << true;
  }
  void extreme_counts_from_one_mouse_are_flagged_and_the_others_track() {
    // The default robot's 4 mice on arcs; every report of one mouse replaced
    // by 32767 counts on each axis (a broken sensor at full scale, e.g. a
    // lens lifted over a glossy spot), constant or flipping sign every
    // report. The pose must stay finite, the mouse must be flagged in the
    // steps it reported in, and the path must end where the good mice say.
    QFETCH(int, bad);
    QFETCH(bool, alternating);
    const SimulatedRobot robot = default_simulated_robot();
    QVERIFY(robot.mice.size() >= 4);
    SimulationOptions opt;
    opt.scenario = Scenario::arcs;
    opt.seed = 3;
    opt.duration_s = 10.0;
    auto sim = make_simulator(robot, opt);
    std::vector<Frame> frames, buf(1024);
    std::size_t bad_reports = 0;
    std::int64_t first_bad_us = -1;
    for (;;) {
      auto n = sim->read(buf);
      QVERIFY(n.ok());
      if (*n == 0) break;
      for (std::size_t i = 0; i < *n; ++i) {
        Frame f = buf[i];
        if (f.device == bad && f.kind == FrameKind::motion) {
          const int sign = alternating && (bad_reports % 2) ? -1 : 1;
          ++bad_reports;
          if (first_bad_us < 0) first_bad_us = f.t_us;
          f.dx = sign * 32767;
          f.dy = -sign * 32767;
        }
        frames.push_back(f);
      }
    }
    QVERIFY(bad_reports > 100);
    const Calibration cal = calibration_of(robot);
    const Tracked t = track(cal, sim->devices(), frames);
    QVERIFY(t.all_finite);
    // 32767 counts per axis are 0.72 m per report at these mice's ~64,000
    // counts/m, 85 m/s at 125 Hz: far beyond kMaxSensorSpeedMps, so every
    // such report is discarded and the mouse shows `dropped` (or is an
    // outlier) in every step from its first report on — none of its counts
    // may reach the fit.
    std::size_t steps = 0, flagged = 0;
    for (std::size_t s = 0; s < t.health.size(); ++s) {
      if (t.times_s[s] * 1e6 < static_cast<double>(first_bad_us)) continue;
      ++steps;
      flagged += t.health[s][bad] != MouseHealth::ok || t.outlier[s][bad] != 0;
    }
    const Pose2 end = sim->truth().back().pose;
    const double err = std::hypot(t.final_pose.x_m - end.x_m, t.final_pose.y_m - end.y_m);
    qInfo("%zu steps since the first wild report, %zu flagged; end error %.2f mm", steps, flagged, err * 1e3);
    QVERIFY2(steps > 900 && flagged == steps, qPrintable(QStringLiteral("flagged %1 of %2").arg(flagged).arg(steps)));
    // Three good mice over ~2 m with 0.5 mm/√m noise each end a few mm off
    // (tst_tracking_accuracy's runs); 1 cm would mean some of the bad
    // mouse's counts got into the fit (one report is 0.7 m).
    QVERIFY2(err < 1e-2, qPrintable(QString::number(err)));
  }

  // ---- calibrations ---------------------------------------------------------

  void bad_calibrations_are_rejected_naming_the_field_data() {
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("expected");
    const QString head = QStringLiteral(R"({"format":"odomice-calibration","version":1,"mice":[)");
    const auto mouse = [](const char* theta, const char* pos, const char* counts, const char* port = "p") {
      return QStringLiteral(R"({"device":{"port":"%4"},"theta_rad":%1,"position_m":%2,"counts_per_m":%3})")
          .arg(QLatin1String(theta), QLatin1String(pos), QLatin1String(counts), QLatin1String(port));
    };
    const QString ok = mouse("0", "[0,0]", "[1000,1000]");
    // JSON has no NaN / Infinity: both are syntax errors at their line:column;
    // a literal too large for a double is refused by the JSON parser naming it.
    QTest::newRow("NaN") << head + mouse("NaN", "[0,0]", "[1000,1000]") + QStringLiteral("]}")
                         << "bad.json:1:88: not valid JSON";  // NaN starts at column 88
    QTest::newRow("Infinity") << head + mouse("0", "[Infinity,0]", "[1000,1000]") + QStringLiteral("]}")
                              << "not valid JSON";
    QTest::newRow("1e999") << head + mouse("0", "[0,0]", "[1e999,1000]") + QStringLiteral("]}")
                           << "number overflow parsing '1e999'";
    QTest::newRow("zero counts") << head + mouse("0", "[0,0]", "[1000,0]") + QStringLiteral("]}")
                                 << "field mice[0].counts_per_m[1] must be a resolution";
    QTest::newRow("negative counts") << head + mouse("0", "[0,0]", "[-64000,64000]") + QStringLiteral("]}")
                                     << "field mice[0].counts_per_m[0] must be a resolution";
    QTest::newRow("absurd counts") << head + mouse("0", "[0,0]", "[64000,1e12]") + QStringLiteral("]}")
                                   << "field mice[0].counts_per_m[1] must be a resolution from 100 to 1e7";
    QTest::newRow("absurd theta") << head + mouse("1e10", "[0,0]", "[1000,1000]") + QStringLiteral("]}")
                                  << "field mice[0].theta_rad must be an angle within";
    QTest::newRow("millimetres") << head + mouse("0", "[78.2,-129.4]", "[1000,1000]") + QStringLiteral("]}")
                                 << "field mice[0].position_m[0] must be within ±10 m";
    QTest::newRow("duplicate ports") << head + ok + QLatin1Char(',') + mouse("0", "[0.1,0]", "[1000,1000]") +
                                            QStringLiteral("]}")
                                     << "field mice[1].device.port must be unique (same port as mice[0])";
    QTest::newRow("version 2") << QStringLiteral(R"({"format":"odomice-calibration","version":2,"mice":[)") + ok +
                                      QStringLiteral("]}")
                               << "field version must be 1";
    QTest::newRow("version string") << QStringLiteral(R"({"format":"odomice-calibration","version":"1","mice":[)") +
                                           ok + QStringLiteral("]}")
                                    << "field version must be 1";
    QTest::newRow("version 1.5") << QStringLiteral(R"({"format":"odomice-calibration","version":1.5,"mice":[)") + ok +
                                        QStringLiteral("]}")
                                 << "field version must be 1";
    QTest::newRow("version huge") << QStringLiteral(R"({"format":"odomice-calibration","version":18446744073709551615,"mice":[)") +
                                         ok + QStringLiteral("]}")
                                  << "field version must be 1";
    QString many = head;
    for (int i = 0; i < 65; ++i) many += (i ? QStringLiteral(",") : QString()) + mouse("0", "[0,0]", "[1000,1000]", qPrintable(QString::number(i)));
    QTest::newRow("65 mice") << many + QStringLiteral("]}") << "field mice must hold at most 64 mice";
    QTest::newRow("deep nesting") << head + ok + QStringLiteral(R"(],"x":)") + QString(40, QLatin1Char('[')) +
                                         QString(40, QLatin1Char(']')) + QStringLiteral("}")
                                  << "JSON nested deeper than 32 levels";
  }
  void bad_calibrations_are_rejected_naming_the_field() {
    QFETCH(QString, json);
    QFETCH(QString, expected);
    auto cal = parse_calibration(json.toStdString(), "bad.json");
    QVERIFY2(!cal.ok(), qPrintable(json));
    QCOMPARE(cal.error().code, Errc::parse_error);
    const QString msg = QString::fromStdString(cal.error().message);
    QVERIFY2(msg.startsWith(QStringLiteral("bad.json")), qPrintable(msg));
    QVERIFY2(msg.contains(expected), qPrintable(msg));
    QVERIFY2(!msg.contains(QLatin1Char('\n')), qPrintable(msg));
  }

  void oversized_calibration_file_is_refused_unread() {
    // A 2 MiB file (e.g. a recording passed as --params): refused by size.
    const std::string big = path("big.json");
    write_text(big, std::string(2 << 20, ' ') + "{}");
    auto cal = load_calibration(big);
    QVERIFY(!cal.ok());
    QCOMPARE(cal.error().code, Errc::parse_error);
    QVERIFY2(cal.error().message == big + ": larger than 1048576 bytes (not a calibration file?)",
             cal.error().message.c_str());
    // The simulator's mice files and `odomice export` read through the same bound.
    auto robot = load_simulated_robot(big);
    QVERIFY(!robot.ok());
    QCOMPARE(robot.error().message, cal.error().message);
    const Run r = odomice_cli({QStringLiteral("export"), QStringLiteral("--format"), QStringLiteral("json"),
                               QString::fromStdString(big), QStringLiteral("-o"), dir_.filePath(QStringLiteral("x.json"))});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.trimmed() == QByteArray("odomice: ") + QByteArray::fromStdString(cal.error().message), r.err.constData());
  }

  void calibrate_stopped_by_rlimit_fsize_keeps_the_previous_file() {
    // A disk filling up while `odomice calibrate -o` saves: RLIMIT_FSIZE of
    // one 512-byte block (the calibration is larger). With SIGXFSZ ignored,
    // write() fails with EFBIG: a one-line error, exit 1. With SIGXFSZ at
    // its default the process is killed mid-save. Either way the previous
    // file must be byte-identical and no temporary file left by the error path.
    const QString d = dir_.path() + QStringLiteral("/cal");
    QVERIFY(QDir().mkpath(d));
    const QString fw = d + QStringLiteral("/fw.yaml"), spin = d + QStringLiteral("/spin.yaml"),
                  cal = d + QStringLiteral("/cal.json");
    QCOMPARE(odomice_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("forward"),
                          QStringLiteral("-o"), fw}).exit_code, 0);
    QCOMPARE(odomice_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("spin"),
                          QStringLiteral("-o"), spin}).exit_code, 0);
    const QStringList calibrate{QStringLiteral("calibrate"), QStringLiteral("--forward"), fw,
                                QStringLiteral("--distance"), QStringLiteral("0.55"), QStringLiteral("--spin"), spin,
                                QStringLiteral("--turns"), QStringLiteral("1"), QStringLiteral("-o"), cal};
    const Run first = odomice_cli(calibrate);
    QVERIFY2(first.exit_code == 0, first.err.constData());
    // Make the previous file recognisably different from what calibrate writes.
    std::string previous = read_text(cal.toStdString());
    QVERIFY(previous.size() > 1024);
    previous.insert(previous.find('{') + 1, "\n  \"team_note\": \"the file from yesterday\",");
    write_text(cal.toStdString(), previous);

    QString args;
    for (const QString& a : calibrate) args += QStringLiteral(" '") + a + QLatin1Char('\'');
    const QString cli = QStringLiteral("'" ODOMICE_CLI "'");
    // SIGXFSZ ignored (inherited across exec): a clear error.
    const Run efbig = run(QStringLiteral("/bin/sh"),
                          {QStringLiteral("-c"), QStringLiteral("trap '' XFSZ; ulimit -f 1; exec ") + cli + args});
    QVERIFY(!efbig.crashed);
    QCOMPARE(efbig.exit_code, 1);
    const QString err = QString::fromUtf8(efbig.err).trimmed();
    const QString last = err.split(QLatin1Char('\n')).last();
    QVERIFY2(last.startsWith(QStringLiteral("odomice: ") + cal + QStringLiteral(": write failed: File too large")) &&
                 last.endsWith(QStringLiteral("(the previous file is unchanged)")),
             qPrintable(err));
    QVERIFY(read_text(cal.toStdString()) == previous);
    QCOMPARE(QDir(d).entryList(QDir::Files).size(), 3);  // fw, spin, cal: no temporary left
    // SIGXFSZ at its default: killed while writing the temporary file.
    const Run killed = run(QStringLiteral("/bin/sh"), {QStringLiteral("-c"), QStringLiteral("ulimit -f 1; exec ") + cli + args});
    QVERIFY2(killed.crashed || killed.exit_code != 0, killed.err.constData());
    QVERIFY(read_text(cal.toStdString()) == previous);
  }

  // ---- soak -----------------------------------------------------------------

  void soak_is_deterministic_finite_and_flat() {
    // The default robot with all 4 mice at 1 kHz, arcs for ODOMICE_SOAK_S
    // simulated seconds, fed to the estimator as fast as possible, twice.
    // Default: an hour in optimised builds (2.8 s per run here), 10 minutes
    // in Debug / sanitizer builds (4.7 s per run under ASan; the `bench`
    // test tst_faults_soak_hour runs the hour there too). Memory:
    // the source streams and the estimator keeps a bounded state, so the
    // peak RSS after the first sixth must not grow by more than 8 MiB by the
    // end. Over the last 5/6 of an hour (11.7 M frames, 300 k steps) that
    // catches a leak of 1 byte per frame or 28 bytes per step; over 10
    // minutes, 4 bytes per frame or 170 bytes per step.
    const char* env = std::getenv("ODOMICE_SOAK_S");
#ifdef NDEBUG
    constexpr double kDefaultSoakS = 3600.0;
#else
    constexpr double kDefaultSoakS = 600.0;
#endif
    const double seconds = env ? std::atof(env) : kDefaultSoakS;
    QVERIFY(seconds > 0);
    SimulatedRobot robot = default_simulated_robot();
    QVERIFY(robot.mice.size() >= 4);
    robot.mice.resize(4);
    for (auto& m : robot.mice) m.poll_hz = 1000.0;
    const Calibration cal = calibration_of(robot);

    struct Outcome {
      std::uint64_t hash = 1469598103934665603ull;
      std::uint64_t frames = 0, steps = 0;
      bool finite = true;
      long hwm_early_kib = 0, hwm_end_kib = 0;
      Pose2 end;
    };
    const auto soak = [&](Outcome& o) {
      SimulationOptions opt;
      opt.scenario = Scenario::arcs;
      opt.seed = 42;
      opt.duration_s = seconds;
      auto sim = make_simulator(robot, opt);
      auto map = match_devices(cal, sim->devices());
      QVERIFY(map.ok());
      Estimator est(cal.mice, *map);
      const auto mix = [&o](const void* p, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) o.hash = (o.hash ^ b[i]) * 1099511628211ull;
      };
      const auto on_step = [&](const Step& s) {
        ++o.steps;
        mix(&s.pose, sizeof s.pose);
        mix(&s.twist, sizeof s.twist);
        mix(s.outlier.data(), s.outlier.size());
        if (!std::isfinite(s.pose.x_m) || !std::isfinite(s.pose.y_m) || !std::isfinite(s.pose.phi_rad)) o.finite = false;
      };
      std::vector<Frame> buf(4096);
      const auto early_us = kSimulationStartUs + static_cast<std::int64_t>(seconds / 6 * 1e6);
      for (;;) {
        auto n = sim->read(buf);
        QVERIFY2(n.ok(), n.ok() ? "" : n.error().message.c_str());
        if (*n == 0) break;
        for (std::size_t i = 0; i < *n; ++i) est.push(buf[i], on_step);
        o.frames += *n;
        if (o.hwm_early_kib == 0 && buf[*n - 1].t_us >= early_us) o.hwm_early_kib = odomice::test::peak_rss_kib();
      }
      est.finish(on_step);
      o.end = est.pose();
      o.hwm_end_kib = odomice::test::peak_rss_kib();
    };
    QElapsedTimer timer;
    timer.start();
    Outcome a, b;
    soak(a);
    const double first_s = timer.elapsed() / 1000.0;
    soak(b);
    qInfo("soak: %.0f s simulated, %llu frames, %llu steps; %.1f s per run; VmHWM %ld -> %ld KiB",
          seconds, static_cast<unsigned long long>(a.frames), static_cast<unsigned long long>(a.steps), first_s,
          a.hwm_early_kib, a.hwm_end_kib);
    // 4 mice × 1 kHz while moving (arcs move almost all the time).
    QVERIFY2(a.frames > static_cast<std::uint64_t>(seconds * 4000 * 0.9), qPrintable(QString::number(a.frames)));
    QVERIFY(a.finite && b.finite);
    QCOMPARE(b.frames, a.frames);
    QCOMPARE(b.steps, a.steps);
    QCOMPARE(b.hash, a.hash);  // bit-identical steps
    QVERIFY(a.hwm_early_kib > 0);
    QVERIFY2(a.hwm_end_kib - a.hwm_early_kib < 8 * 1024,
             qPrintable(QStringLiteral("VmHWM %1 -> %2 KiB").arg(a.hwm_early_kib).arg(a.hwm_end_kib)));
    // The second run must not need more memory than the first had.
    QVERIFY2(b.hwm_end_kib - a.hwm_end_kib < 8 * 1024,
             qPrintable(QStringLiteral("VmHWM %1 -> %2 KiB").arg(a.hwm_end_kib).arg(b.hwm_end_kib)));
    // The arcs pattern stays inside a 1.75 m × 1.4 m box however long it runs.
    QVERIFY2(std::abs(a.end.x_m) < 3.0 && std::abs(a.end.y_m) < 3.0,
             qPrintable(QStringLiteral("%1 %2").arg(a.end.x_m).arg(a.end.y_m)));
  }
};

QTEST_GUILESS_MAIN(TestFaults)
#include "tst_faults.moc"
