#include "live_cli.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <vector>

#include "cli_support.hpp"
#include "live_trace.hpp"
#include "odomice/live_source.hpp"
#include "odomice/pose_csv.hpp"
#include "odomice/stream_clock.hpp"

namespace odomice::cli {
namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int) { g_stop = 1; }

}  // namespace

void install_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking call returns EINTR at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() { return g_stop != 0; }

int run_track_live(const Calibration& calibration, const std::string& params_path,
                   const EstimatorOptions& options, const std::string& output) {
  install_stop_signals();
  // read() returns at least once a step (5–50 ms) while the mice are still,
  // so the rows that say "standing still" come out one step late, not 50 ms.
  LiveOptions live;
  live.read_timeout = std::chrono::milliseconds(std::clamp(static_cast<int>(std::lround(options.period_s * 1e3)), 5, 50));
  auto source = LiveSource::open({}, live);
  if (!source) return report(source.error());
  const auto devices = (*source)->devices();
  auto device_to_mouse = match_devices(calibration, devices);
  if (!device_to_mouse)
    return report(Error{device_to_mouse.error().code,
                        "live mice: " + device_to_mouse.error().message + " in " + params_path});
  EstimatorOptions live_options = options;
  live_options.reorder_window_s = std::max(live_options.reorder_window_s, kLiveReorderWindowS);
  Estimator estimator(calibration.mice, *device_to_mouse, live_options);

  LiveTrace trace;  // $ODOMICE_LIVE_TRACE: the estimator's input, to redo the run offline
  if (!trace.open_from_env(devices))
    return report(Error{Errc::io_error, trace.path() + ": cannot open for writing (" + kLiveTraceEnv + ")"});

  OutputFile out(output);
  if (!out.ok()) return report(Error{Errc::io_error, output + ": cannot open for writing"});
  PoseCsvWriter csv(out.get(), calibration.mice.size());
  csv.write_header();
  std::fflush(out.get());
  // One row per step, flushed: a robot's runtime reads this through a pipe.
  const StepCallback on_step = [&](const Step& step) {
    csv.write(step);
    std::fflush(out.get());
  };

  // Steps close on wall-clock time too: a robot's runtime must still see
  // rows saying it stands still (odomice/stream_clock.hpp).
  StreamClock clock;
  std::vector<Frame> frames(4096);
  while (!stop_requested()) {
    auto n = (*source)->read(frames);
    if (!n) return report(n.error());
    // One wall-clock read per read(): its frames were all read at that moment.
    const auto read_at = StreamClock::WallClock::now();
    for (std::size_t i = 0; i < *n; ++i) {
      if (frames[i].device >= device_to_mouse->size()) continue;
      if (frames[i].kind == FrameKind::motion) clock.saw(frames[i].t_us, read_at);
      trace.push(frames[i]);
      estimator.push(frames[i], on_step);
    }
    if (clock.known()) {
      const std::int64_t now_us = clock.now_us();
      trace.advance(now_us);
      estimator.advance(now_us, on_step);
    }
    if (csv.failed()) break;  // the reader of the pipe went away
  }
  (*source)->stop();
  estimator.finish(on_step);
  if (!trace.finish()) return report(Error{Errc::io_error, trace.path() + ": write failed (" + kLiveTraceEnv + ")"});
  if (!out.close())
    return report(Error{Errc::io_error, (output.empty() ? std::string("stdout") : output) + ": write failed"});
  return kExitOk;
}

}  // namespace odomice::cli
