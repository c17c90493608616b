// SPDX-License-Identifier: MIT
// Seek latency in odomice-gui's replay of a 30-min recording (4 mice at
// 1 kHz, 7.0 M frames, 1.68 GB; the file bench_track writes, reused):
// from TrackingSession::seek() to the history holding the steps up to the
// target, drained on the GUI thread — with estimator checkpoints (every 10 s,
// frames re-read from the worker's FrameLog) vs re-opening the recording and
// re-running from its start (what seeking did before). Paused, as a user
// drags the replay bar. ODOMICE_BENCH_MINUTES changes the length.
#include <QApplication>
#include <QElapsedTimer>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "odomice/calibration_file.hpp"
#include "odomice/recording.hpp"
#include "odomice/simulator.hpp"
#include "tracking_session.hpp"

using namespace odomice;
using namespace odomice::ui;

namespace {

long long file_size(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? static_cast<long long>(st.st_size) : -1;
}

SimulatedRobot bench_robot() {
  SimulatedRobot robot = default_simulated_robot();
  for (auto& m : robot.mice) m.poll_hz = 1000.0;
  return robot;
}

// bench_track's file: /tmp/odomice-bench-track-<s>s-4mice-1khz.yaml with
// PATH.meta "frames bytes"; written here when missing.
std::string recording(double minutes) {
  const std::string path = "/tmp/odomice-bench-track-" + std::to_string(std::lround(minutes * 60)) + "s-4mice-1khz.yaml";
  {
    std::ifstream in(path + ".meta");
    std::size_t frames = 0;
    long long bytes = 0;
    if (in >> frames >> bytes && bytes == file_size(path)) return path;
  }
  SimulationOptions o;
  o.scenario = Scenario::arcs;
  o.duration_s = minutes * 60.0;
  auto src = make_simulator(bench_robot(), o);
  auto w = RecordingWriter::create(path, src->devices());
  if (!w) return {};
  std::size_t frames = 0;
  if (!for_each_frame(*src, [&](const Frame& f) {
        ++frames;
        return (*w)->write(f);
      }))
    return {};
  if (!(*w)->close()) return {};
  std::ofstream(path + ".meta") << frames << ' ' << file_size(path) << '\n';
  return path;
}

// Waits (GUI event loop running) until the history reaches `target_s`.
double seek_ms(TrackingSession& session, double target_s) {
  QElapsedTimer t;
  t.start();
  session.seek(target_s);
  const double period_s = session.spec().estimator.period_s;
  for (;;) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    session.drain();
    const auto& ts = session.history().t_s();
    if (!ts.empty() && ts.back() > target_s - period_s && ts.back() <= target_s + period_s &&
        session.streamTimeS() <= target_s)
      break;
    if (t.elapsed() > 600000) return -1;
  }
  return double(t.nsecsElapsed()) * 1e-6;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  double minutes = 30.0;
  if (const char* m = std::getenv("ODOMICE_BENCH_MINUTES")) minutes = std::atof(m);
  const std::string rec = recording(minutes);
  if (rec.empty()) {
    std::printf("cannot write the recording\n");
    return 1;
  }
  const std::string cal = "/tmp/odomice-bench-seek-calibration.json";
  if (!save_calibration(calibration_of(bench_robot()), cal)) return 1;
  SourceSpec spec;
  spec.kind = SourceKind::recording;
  spec.recording_path = rec;
  spec.calibration_path = cal;
  std::printf("%s: %.2f GB, %.0f min, 10 ms steps\n", rec.c_str(), double(file_size(rec)) * 1e-9, minutes);

  const double end_s = minutes * 60.0;
  // Back from the end, forward within what was seen, back to the start, forward again.
  const std::vector<double> targets = {0.5 * end_s, 0.83 * end_s, 0.05 * end_s, 0.99 * end_s};
  std::vector<double> with_checkpoints, reopening;
  for (const bool checkpoints : {true, false}) {
    TrackingSession session;
    session.setSeekFromCheckpoints(checkpoints);
    session.setSpeed(0.0);
    QElapsedTimer play;
    play.start();
    if (!session.open(spec)) return 1;
    while (!session.isFinished()) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    const double play_s = double(play.nsecsElapsed()) * 1e-9;
    std::printf("%s: played to the end flat out in %.1f s (%zu steps, %zu checkpoints)\n",
                checkpoints ? "checkpoints" : "re-open", play_s, session.history().size(), session.checkpointCount());
    session.setPaused(true);
    for (const double t : targets) (checkpoints ? with_checkpoints : reopening).push_back(seek_ms(session, t));
  }
  std::printf("\nseek (paused) to        checkpoints + frame log   re-open + re-run   ratio\n");
  double worst = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const char* how = i == 0 ? "back from the end" : i == 1 ? "forward" : i == 2 ? "back to the start" : "forward to the end";
    std::printf("%6.0f s (%-18s) %10.0f ms %20.0f ms %8.1fx\n", targets[i], how, with_checkpoints[i], reopening[i],
                reopening[i] / with_checkpoints[i]);
    if (i % 2 == 0) worst = std::max(worst, with_checkpoints[i]);
  }
  std::printf("frame log: ~%.0f MB (12 bytes per frame)\n", double(file_size(rec)) / 238.0 * 12 * 1e-6);
  std::printf("worst backward seek: %.0f ms\n", worst);
  return 0;
}
