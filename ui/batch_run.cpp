#include "batch_run.hpp"

#include <cmath>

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
  std::vector<Frame> frames(8192);
  for (;;) {
    if (cancel && cancel->load()) return Error{Errc::invalid_argument, "cancelled"};
    auto n = opened->source->read(frames);
    if (!n) return std::move(n).error();
    if (*n == 0) break;
    bool past = false;
    for (std::size_t i = 0; i < *n; ++i) {
      if (frames[i].t_us > until_us) {
        past = true;
        break;
      }
      estimator.push(frames[i], on_step);
    }
    if (past) break;
  }
  estimator.finish(on_step);
  if (path.size() > 1) path.front().t_s = path[1].t_s;
  return path;
}

}  // namespace odomice::ui
