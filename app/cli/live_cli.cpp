// SPDX-License-Identifier: MIT
#include "live_cli.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <vector>

#include "cli_support.hpp"
#include "live_trace.hpp"
#include "odomice/live_source.hpp"
#include "odomice/tracking_run.hpp"
#include "track_sinks.hpp"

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
  TrackerOptions tracker_options;
  tracker_options.estimator = options;
  tracker_options.live = true;
  tracker_options.delivery_latency_us = (*source)->delivery_latency_us();
  auto tracker = Tracker::create(calibration, devices, tracker_options);
  if (!tracker)
    return report(Error{tracker.error().code, "live mice: " + tracker.error().message + " in " + params_path});

  LiveTrace trace;  // $ODOMICE_LIVE_TRACE: the estimator's input, to redo the run offline
  if (!trace.open_from_env(devices))
    return report(Error{Errc::io_error, trace.path() + ": cannot open for writing (" + kLiveTraceEnv + ")"});
  tracker->add_sink(trace);

  OutputFile out(output);
  if (!out.ok()) return report(Error{Errc::io_error, output + ": cannot open for writing"});
  PoseCsvSink csv(out.get(), calibration.mice.size(), true);
  tracker->add_sink(csv);
  CoastWarning coast_warning;
  tracker->add_sink(coast_warning);

  // Steps close on the wall clock too (the live idle rule, tracker.hpp): a
  // robot's runtime must still see rows saying it stands still.
  TrackingRun run(**source, *tracker);
  while (!stop_requested()) {
    auto r = run.round();
    if (!r) return report(r.error());
    if (r->ended || csv.failed()) break;  // csv: the reader of the pipe went away
  }
  (*source)->stop();
  tracker->finish();
  if (!trace.finish()) return report(Error{Errc::io_error, trace.path() + ": write failed (" + kLiveTraceEnv + ")"});
  if (!out.close())
    return report(Error{Errc::io_error, (output.empty() ? std::string("stdout") : output) + ": write failed"});
  return kExitOk;
}

}  // namespace odomice::cli
