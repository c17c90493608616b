// SPDX-License-Identifier: MIT
// umockdev_bed.hpp — fake mice for tests that run `umockdev-run ... -- odomice ...`.
//
// A Bed writes the umockdev files for its devices (udev description, evdev
// ioctl dumps from fake_mouse.hpp, evemu events to replay) into a temporary
// folder and runs the CLI, or a shell script around it, under umockdev-run.
// Used by the device tier's CLI tests (tst_live_cli, tst_live_track_idle,
// tst_faults_record, tests/remote/tst_remote_live); the including target
// defines ODOMICE_CLI and UMOCKDEV_RUN.
#pragma once

#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "fake_mouse.hpp"
#include "process_run.hpp"

namespace odomice::test {

// odomice ARGS outside the bed (reading back what a test recorded).
inline Run run_odomice(const QStringList& args, int timeout_ms = 20000) {
  return run_process(QStringLiteral(ODOMICE_CLI), args, timeout_ms);
}

// Motion of one fake mouse: `n` <= 400 reports 2 ms apart, with known sums.
// The stamps stay within 5.100000..5.898000 s: umockdev 0.17 parses the
// microseconds of an evemu line with a leading zero as octal ("5.004000"
// becomes 5.002048), which a kernel device never does.
//
// Each file starts with a bare SYN_REPORT at kMotionLeadInUs, so the motion
// starts 1 s after the node is opened (umockdev replays from the open). The
// fake node is a pty: once more than 4095 bytes wait in it (57 reports at
// 72 bytes, 114 ms of this motion) a read() returns 4095 bytes, splitting an
// input_event, which libevdev rejects with EINVAL — a real evdev node only
// ever returns whole events. An ASan-built `odomice record` took ~110 ms
// from open to its first read and lost every mouse that way; the lead-in
// gives any build on a loaded machine a second to start reading.
inline constexpr std::int64_t kMotionLeadInUs = 4'100'000;

struct Injected {
  std::string events;
  long long sum_x = 0, sum_y = 0;
  int frames = 0;
  long long last_dx = 0, last_dy = 0;  // the last report's counts
};

inline Injected motion(int n, int seed) {
  Injected m;
  m.events = evemu_line(kMotionLeadInUs, 0, 0, 0);  // EV_SYN SYN_REPORT, no motion
  for (int k = 0; k < n; ++k) {
    const int dx = (k * 7 + seed) % 23 - 11, dy = (k * 5 + 3 * seed) % 19 - 9;
    const int x = (dx == 0 && dy == 0) ? 1 : dx;  // no empty report
    m.events += evemu_motion(5'100'000 + k * 2000, x, dy);
    m.sum_x += x;
    m.sum_y += dy;
    m.last_dx = x;
    m.last_dy = dy;
    ++m.frames;
  }
  return m;
}

inline FakeDevice fake(int n, const std::string& name, const std::string& phys) {
  FakeDevice d;
  d.event_number = n;
  d.input_number = n + 20;
  d.name = name;
  d.phys = phys;
  return d;
}

// The live-tracking push of the CLI tests: three mice (Mouse A..C on ports
// usb-0000:00:14.0-1..3, /dev/input/event10..12), each reporting REL_Y −20
// 150 times 8 ms apart from stamp 5.1 s: with push_calibration() (noses
// forward, 10000 counts/m) a 0.3 m straight push at 0.25 m/s whose last
// report is stamped kPushEndS. Each file starts with a bare SYN_REPORT at
// `lead_in_us`, so the motion starts (5.1 s − lead_in) after the nodes are
// opened, and the timelines do not depend on when each node was opened.
inline constexpr double kPushEndS = 5.1 + 149 * 0.008;

inline std::vector<FakeDevice> push_mice() {
  return {fake(10, "Mouse A", "usb-0000:00:14.0-1/input0"), fake(11, "Mouse B", "usb-0000:00:14.0-2/input0"),
          fake(12, "Mouse C", "usb-0000:00:14.0-3/input0")};
}

inline std::vector<Injected> push_motion(std::int64_t lead_in_us) {
  std::vector<Injected> motion(3);
  for (auto& m : motion) {
    m.events = evemu_line(lead_in_us, 0, 0, 0);  // EV_SYN SYN_REPORT
    for (int k = 0; k < 150; ++k) {
      m.events += evemu_motion(5'100'000 + k * 8000, 0, -20);
      m.sum_y -= 20;
      ++m.frames;
    }
  }
  return motion;
}

class Bed {
 public:
  // Device i replays motion[i] (none when motion is shorter).
  explicit Bed(const std::vector<FakeDevice>& devices, const std::vector<Injected>& motion = {}) {
    std::string description;
    for (std::size_t i = 0; i < devices.size(); ++i) {
      const auto& d = devices[i];
      description += umockdev_description(d) + "\n";
      const QString node = QString::fromStdString(d.node()) + QLatin1Char('=');
      const QString stem = dir_.filePath(QStringLiteral("event") + QString::number(d.event_number));
      write_file(stem + QStringLiteral(".ioctl"), ioctl_dump(d));
      args_ << QStringLiteral("-i") << node + stem + QStringLiteral(".ioctl");
      if (i < motion.size()) {
        write_file(stem + QStringLiteral(".events"), motion[i].events);
        args_ << QStringLiteral("-e") << node + stem + QStringLiteral(".events");
      }
    }
    write_file(dir_.filePath(QStringLiteral("mice.umockdev")), description);
  }

  // odomice ARGS under umockdev-run.
  Run run(const QStringList& odomice_args, int timeout_ms = 20000) const {
    return exec(QStringList{QStringLiteral(ODOMICE_CLI)} + odomice_args, timeout_ms);
  }
  // `sh -c SCRIPT` under umockdev-run (for pipes, signals, waiting on files).
  Run run_shell(const QString& script, int timeout_ms = 20000) const {
    return exec({QStringLiteral("sh"), QStringLiteral("-c"), script}, timeout_ms);
  }
  // Live `odomice track --params CALIBRATION` on the bed's mice for
  // `seconds`, then SIGTERM: its CSV rows in Run::out. With a `trace` path,
  // its input is traced there (ODOMICE_LIVE_TRACE, app/cli/live_trace.hpp)
  // for offline_replay.hpp's replay_trace.
  Run run_track(const QString& calibration, int seconds, const QString& trace = {}) const {
    const QString env = trace.isEmpty() ? QString() : QStringLiteral("ODOMICE_LIVE_TRACE='%1' ").arg(trace);
    return run_shell(QStringLiteral("%1'%2' track --params '%3' & pid=$!; sleep %4; kill -TERM $pid; wait $pid")
                         .arg(env, QStringLiteral(ODOMICE_CLI), calibration, QString::number(seconds)));
  }
  QString path(const QString& name) const { return dir_.filePath(name); }

  // Writes the calibration of push_mice() (noses forward, 10000 counts/m,
  // a triangle around the origin) into the bed; returns its path.
  QString push_calibration() const {
    const QString cal = path(QStringLiteral("cal.json"));
    write_file(cal, R"({"format":"odomice-calibration","version":1,"surface":"test","mice":[
      {"device":{"port":"usb-0000:00:14.0-1"},"theta_rad":0,"position_m":[0.1,0.1],"counts_per_m":[10000,10000]},
      {"device":{"port":"usb-0000:00:14.0-2"},"theta_rad":0,"position_m":[0.1,-0.1],"counts_per_m":[10000,10000]},
      {"device":{"port":"usb-0000:00:14.0-3"},"theta_rad":0,"position_m":[-0.1,0.0],"counts_per_m":[10000,10000]}]})");
    return cal;
  }

  static void write_file(const QString& path, const std::string& text) {
    std::ofstream f(path.toStdString(), std::ios::binary);
    f << text;
  }

 private:
  Run exec(const QStringList& command, int timeout_ms) const {
    QStringList args{QStringLiteral("-d"), dir_.filePath(QStringLiteral("mice.umockdev"))};
    args << args_ << QStringLiteral("--") << command;
    return run_process(QStringLiteral(UMOCKDEV_RUN), args, timeout_ms);
  }

  QTemporaryDir dir_;
  QStringList args_;
};

}  // namespace odomice::test
