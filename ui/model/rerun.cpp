// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/rerun.hpp"

#include <cmath>
#include <cstdint>

#include "odomice/tracking_run.hpp"

namespace odomice::ui {

Result<std::vector<TimedPose>> rerun(const SourceSpec& spec, double until_s, const std::atomic<bool>* cancel) {
  if (spec.kind == SourceKind::live) return Error{Errc::unsupported, "live mice cannot be re-run: record them first"};
  auto opened = open_source(spec);
  if (!opened) return std::move(opened).error();
  Tracker tracker(opened->mice, opened->device_to_mouse, TrackerOptions{spec.estimator});
  std::vector<TimedPose> path{{0.0, Pose2{}}};
  auto on_step = [&path](const Step& s) { path.push_back({s.t_s, s.pose}); };
  StepFunctionSink<decltype(on_step)> sink(on_step);
  tracker.add_sink(sink);
  // As `odomice track` does, stopped early at until_s; `cancel` is polled
  // between reads.
  TrackingRunOptions run_options;
  if (until_s >= 0) run_options.stop_after_us = std::int64_t(std::llround(until_s * 1e6));
  TrackingRun run(*opened->source, tracker, run_options);
  bool cancelled = false;
  Status read = run.run([&](std::chrono::microseconds) {
    cancelled = cancel && cancel->load(std::memory_order_relaxed);
    return !cancelled;
  });
  if (!read) return std::move(read).error();
  if (cancelled) return Error{Errc::invalid_argument, "cancelled"};
  if (path.size() > 1) path.front().t_s = path[1].t_s;
  return path;
}

}  // namespace odomice::ui
