#include "batch_run.hpp"

#include <cmath>
#include <cstdint>

#include "odomice/estimator.hpp"

namespace odomice::ui {

Result<std::vector<TimedPose>> run_batch(const SourceSpec& spec, double until_s, const std::atomic<bool>* cancel) {
  if (spec.kind == SourceKind::live) return Error{Errc::unsupported, "live mice cannot be re-run: record them first"};
  auto opened = open_source(spec);
  if (!opened) return std::move(opened).error();
  Estimator estimator(opened->mice, opened->device_to_mouse, spec.estimator);
  std::vector<TimedPose> path{{0.0, Pose2{}}};
  const StepCallback on_step = [&path](const Step& s) { path.push_back({s.t_s, s.pose}); };
  const std::int64_t until_us = until_s < 0 ? INT64_MAX : std::int64_t(std::llround(until_s * 1e6));
  // cmd_track's loop (for_each_frame, push, finish), stopped early at until_s.
  bool reached_until = false;
  Status read = for_each_frame(*opened->source, [&](const Frame& f) -> Status {
    if (f.t_us > until_us) {
      reached_until = true;
      return Error{Errc::invalid_argument, "stop"};  // not an error: the end asked for
    }
    if (cancel && cancel->load(std::memory_order_relaxed)) return Error{Errc::invalid_argument, "cancelled"};
    estimator.push(f, on_step);
    return {};
  });
  if (!read && !reached_until) return std::move(read).error();
  estimator.finish(on_step);
  if (path.size() > 1) path.front().t_s = path[1].t_s;
  return path;
}

}  // namespace odomice::ui
