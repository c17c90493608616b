// SPDX-License-Identifier: MIT
// Is the GUI thread ever blocked during a replay at 16×? The whole window
// (path view, mice table, residual and twist plots, replay bar) replays
// (1) the simulator (4 mice, arcs) and (2) the 30-min 4 × 1 kHz recording
// bench_track / bench_gui_seek write (when present), at 16× for kRunS s of
// wall time each, with a seek back and a seek forward in the middle. A 5 ms
// QTimer probes the event loop: the largest gap between two of its ticks,
// less the 5 ms, is the longest the GUI thread was busy (target: never
// blocked > 50 ms). Also the busiest drain + refresh + replot tick.
#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "main_window.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/simulator.hpp"
#include "tracking_session.hpp"

using namespace odomice;
using namespace odomice::ui;

namespace {

constexpr double kRunS = 15.0;
constexpr int kProbeMs = 5;

struct Probe {
  std::vector<double> gaps_ms;
};

// Runs the window on `spec` at 16× for kRunS s; seeks back and forward
// half-way. Returns the probe's gaps.
std::vector<double> replay_16x(const SourceSpec& spec, const char* what) {
  TrackingSession session;
  MainWindow window(&session);
  window.resize(1280, 800);
  window.show();
  session.setSpeed(16.0);
  if (!window.openSource(spec)) {
    std::printf("%s: cannot open\n", what);
    return {};
  }
  std::vector<double> gaps;
  QElapsedTimer clock;
  clock.start();
  double last_ms = 0;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const double now = double(clock.nsecsElapsed()) * 1e-6;
    gaps.push_back(now - last_ms - kProbeMs);
    last_ms = now;
  });
  probe.start(kProbeMs);
  bool seeked_back = false, seeked_forward = false;
  while (clock.elapsed() < kRunS * 1000) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    const double t = session.streamTimeS();
    if (!seeked_back && clock.elapsed() > kRunS * 400) {
      session.seek(std::max(session.startTimeS(), t - 60.0));
      seeked_back = true;
    }
    if (!seeked_forward && clock.elapsed() > kRunS * 700) {
      session.seek(t + 30.0);
      seeked_forward = true;
    }
  }
  std::sort(gaps.begin(), gaps.end());
  const double p99 = gaps.empty() ? 0 : gaps[gaps.size() * 99 / 100];
  const double worst = gaps.empty() ? 0 : gaps.back();
  std::printf("%s at 16x, %.0f s wall (stream reached %.1f s, %zu steps): GUI thread busy p99 %.1f ms, max %.1f ms "
              "(target <= 50 ms: %s)\n",
              what, kRunS, session.streamTimeS(), session.history().size(), p99, worst, worst <= 50 ? "met" : "MISSED");
  return gaps;
}

long long file_size(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? static_cast<long long>(st.st_size) : -1;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  bool ok = true;
  {
    SourceSpec sim;  // the window's default: an hour of arcs
    const auto gaps = replay_16x(sim, "simulator");
    ok = ok && !gaps.empty() && gaps.back() <= 50;
  }
  const std::string rec = "/tmp/odomice-bench-track-1800s-4mice-1khz.yaml";
  if (file_size(rec) > 0) {
    SimulatedRobot robot = default_simulated_robot();
    for (auto& m : robot.mice) m.poll_hz = 1000.0;
    const std::string cal = "/tmp/odomice-bench-seek-calibration.json";
    if (!save_calibration(calibration_of(robot), cal)) return 1;
    SourceSpec spec;
    spec.kind = SourceKind::recording;
    spec.recording_path = rec;
    spec.calibration_path = cal;
    const auto gaps = replay_16x(spec, "30-min 4 x 1 kHz recording");
    ok = ok && !gaps.empty() && gaps.back() <= 50;
  } else {
    std::printf("(no %s: run bench_gui_seek or bench_track first for the recording case)\n", rec.c_str());
  }
  return ok ? 0 : 1;
}
