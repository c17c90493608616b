// SPDX-License-Identifier: MIT
// Collecting one maneuver's counts: sums per mouse and time-aligned steps.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "odomice/calibration_solver.hpp"
#include "tracking_evidence.hpp"

namespace odomice {
namespace {

// Report period of a mouse: the median gap between its frames while it
// moves (gaps over 20 ms are pauses), clamped as the estimator does to
// 1–8.5 ms (1000 Hz .. 125 Hz with jitter).
double report_period_us(const std::vector<std::int64_t>& stamps) {
  std::vector<double> gaps;
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    const double g = static_cast<double>(stamps[i] - stamps[i - 1]);
    if (g > 0 && g <= 20'000) gaps.push_back(g);
  }
  if (gaps.empty()) return 8'000.0;
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  return std::clamp(gaps[gaps.size() / 2], 1'000.0, 8'500.0);
}

using calib::Interval;

}  // namespace

const char* to_string(ManeuverKind kind) noexcept {
  switch (kind) {
    case ManeuverKind::forward: return "forward push";
    case ManeuverKind::lateral: return "lateral push";
    case ManeuverKind::spin: return "spin";
    case ManeuverKind::drive: return "free drive";
  }
  return "?";
}

ManeuverRecorder::ManeuverRecorder(std::size_t mouse_count, std::vector<int> device_to_mouse,
                                   double step_s)
    : mouse_count_(mouse_count),
      device_to_mouse_(std::move(device_to_mouse)),
      step_s_(step_s),
      totals_(mouse_count),
      path_counts_(mouse_count, 0.0) {}

void ManeuverRecorder::push(const Frame& frame) {
  if (frame.device >= device_to_mouse_.size()) return;
  const int mouse = device_to_mouse_[frame.device];
  if (mouse < 0 || static_cast<std::size_t>(mouse) >= mouse_count_) return;
  if (frame.kind == FrameKind::dropped) {
    if (dropped_at_us_ < 0) dropped_at_us_ = frame.t_us;
    return;
  }
  if (frame.kind != FrameKind::motion) return;
  Frame f = frame;
  f.device = static_cast<DeviceIndex>(mouse);
  frames_.push_back(f);
  totals_[mouse].dx += frame.dx;
  totals_[mouse].dy += frame.dy;
  path_counts_[mouse] += std::hypot(double(frame.dx), double(frame.dy));
}

double ManeuverRecorder::duration_s() const noexcept {
  if (frames_.empty()) return 0.0;
  return static_cast<double>(frames_.back().t_us - frames_.front().t_us) * 1e-6;
}

Result<Maneuver> ManeuverRecorder::finish(ManeuverKind kind, double value,
                                          const std::string& origin) const {
  if (dropped_at_us_ >= 0)
    return Error{Errc::invalid_argument,
                 origin + ": the kernel dropped events at t = " +
                     std::to_string(static_cast<double>(dropped_at_us_) * 1e-6) +
                     " s (SYN_DROPPED), so counts are missing; record the " + to_string(kind) +
                     " again"};
  Maneuver m;
  m.kind = kind;
  if (kind == ManeuverKind::spin) m.turns = value;
  else if (kind != ManeuverKind::drive) m.distance_m = value;
  m.origin = origin;
  m.total = totals_;
  m.path_counts = path_counts_;
  m.duration_s = duration_s();
  if (frames_.empty()) return m;

  // Per mouse: the intervals over which each frame's counts accrued.
  std::vector<calib::MouseReports> reports(mouse_count_);
  std::vector<std::vector<std::int64_t>> stamps(mouse_count_);
  for (const Frame& f : frames_) stamps[f.device].push_back(f.t_us);
  std::vector<double> period_us(mouse_count_);
  double max_period_us = 0.0;
  for (std::size_t i = 0; i < mouse_count_; ++i) {
    period_us[i] = report_period_us(stamps[i]);
    max_period_us = std::max(max_period_us, period_us[i]);
  }
  std::vector<double> previous_us(mouse_count_, -1e300);
  for (const Frame& f : frames_) {
    const double end = static_cast<double>(f.t_us);
    const double begin = std::max(previous_us[f.device], end - period_us[f.device]);
    reports[f.device].intervals.push_back(Interval{begin, end, double(f.dx), double(f.dy)});
    previous_us[f.device] = end;
  }

  // Cut every mouse's cumulative counts at common boundaries.
  const double t0 = static_cast<double>(frames_.front().t_us) - max_period_us;
  const double t1 = static_cast<double>(frames_.back().t_us);
  const double step_us = step_s_ * 1e6;
  const auto n_steps = static_cast<std::size_t>(std::ceil((t1 - t0) / step_us));
  m.steps.assign(n_steps, std::vector<CountSum>(mouse_count_));
  for (std::size_t i = 0; i < mouse_count_; ++i) {
    const auto& iv = reports[i].intervals;
    for (const Interval& v : iv) {
      // Spread v over the steps it overlaps.
      const double len = v.end_us - v.begin_us;
      // One step early, so a point mass exactly on a boundary lands in the step it ends.
      auto k0 = static_cast<std::size_t>(std::max(0.0, std::ceil((v.begin_us - t0) / step_us) - 1.0));
      for (std::size_t k = k0; k < n_steps; ++k) {
        const double s0 = t0 + static_cast<double>(k) * step_us, s1 = s0 + step_us;
        if (s0 >= v.end_us) break;
        const double a = std::max(s0, v.begin_us), b = std::min(s1, v.end_us);
        const double frac = len > 0 ? std::max(0.0, b - a) / len : (v.end_us <= s1 ? 1.0 : 0.0);
        m.steps[k][i].dx += frac * v.dx;
        m.steps[k][i].dy += frac * v.dy;
      }
    }
  }
  // Did every mouse track? (tracking_evidence.hpp)
  for (std::size_t i = 0; i < mouse_count_; ++i) reports[i].period_us = period_us[i];
  const double first_us = static_cast<double>(frames_.front().t_us);
  m.steps_begin_s = (t0 - first_us) * 1e-6;
  m.step_s = step_s_;
  m.gaps = calib::find_tracking_gaps(reports, t0, t1);
  for (TrackingGap& g : m.gaps) g.begin_s = std::max(0.0, g.begin_s + m.steps_begin_s);  // from the first frame
  m.peak_counts_per_s = calib::peak_count_rates(reports, t0, step_us, n_steps);
  return m;
}

Result<Maneuver> record_maneuver(Source& source, const std::vector<int>& device_to_mouse,
                                 std::size_t mouse_count, ManeuverKind kind, double value,
                                 const std::string& origin) {
  ManeuverRecorder recorder(mouse_count, device_to_mouse);
  if (Status st = for_each_frame(source, [&](const Frame& f) { recorder.push(f); }); !st)
    return std::move(st).error();
  return recorder.finish(kind, value, origin);
}

}  // namespace odomice
