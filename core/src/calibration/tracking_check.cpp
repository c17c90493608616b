// SPDX-License-Identifier: MIT
// A maneuver's tracking evidence judged with speeds: a silence becomes a
// lift-off, or a loss of track when the mouse was being moved faster than
// it can track; a sustained own speed above the limit is over-speed too.
#include "tracking_check.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "issue_text.hpp"

namespace odomice::calib {
namespace {

constexpr double kFallbackDpi = 1000.0;  // as CalibrationSteps' live distance: a typical optical mouse
constexpr double kMetresPerInch = 0.0254;

struct SensorLimit {
  double counts_per_m = kFallbackDpi / kMetresPerInch;
  double max_speed_mps = kDefaultMaxSensorSpeedMps;
};

// The previous calibration of this mouse (by port; by order where there is
// no port to compare), else udev's nominal DPI, else 1000 dpi.
SensorLimit sensor_limit(const CalibrationInput& in, std::size_t i) {
  const MouseModel* ref = nullptr;
  if (in.reference) {
    for (const MouseModel& r : in.reference->mice)
      if (!r.device.port.empty() && r.device.port == in.mice[i].port) ref = &r;
    if (!ref && in.mice[i].port.empty() && i < in.reference->mice.size()) ref = &in.reference->mice[i];
  }
  SensorLimit l;
  if (ref) {
    l.counts_per_m = 0.5 * (ref->counts_per_m.x + ref->counts_per_m.y);
    if (ref->max_speed_mps > 0) l.max_speed_mps = ref->max_speed_mps;
  } else if (i < in.mouse_dpi.size() && in.mouse_dpi[i] && *in.mouse_dpi[i] > 0) {
    l.counts_per_m = *in.mouse_dpi[i] / kMetresPerInch;
  }
  return l;
}

std::string speed_remedy(const SensorLimit& l) {
  return "drive slower (below " + fmt("%.2f", l.max_speed_mps) + " m/s)";
}

}  // namespace

std::vector<TrackingFault> tracking_faults(const CalibrationInput& in, const Maneuver& m) {
  std::vector<TrackingFault> out;
  const std::string where = m.origin + ": ";
  const std::string into = " s into the " + std::string(to_string(m.kind));
  for (std::size_t i = 0; i < in.mice.size(); ++i) {
    const SensorLimit limit = sensor_limit(in, i);
    std::optional<TrackingFault> first;
    // Its first silence with counts missing.
    const auto gap = std::find_if(m.gaps.begin(), m.gaps.end(), [i](const TrackingGap& g) { return g.mouse == i; });
    if (gap != m.gaps.end()) {
      TrackingFault f;
      f.mouse = i;
      f.at_s = gap->begin_s;
      const double moved_mps = gap->expected_counts / limit.counts_per_m / std::max(gap->duration_s, 1e-6);
      f.over_speed = moved_mps > limit.max_speed_mps;
      if (f.over_speed) {
        f.what = where + mouse_name(in, i) + " lost track at " + fmt("%.2f", f.at_s) + into + ": it was moved at about " +
                 fmt("%.2f", moved_mps) + " m/s, above its tracking limit of " + fmt("%.2f", limit.max_speed_mps) +
                 " m/s, and sent nothing for " + fmt("%.2f", gap->duration_s) + " s";
        f.remedy = speed_remedy(limit);
      } else {
        f.what = where + mouse_name(in, i) + " lifted off at " + fmt("%.2f", f.at_s) + into + ": it sent nothing for " +
                 fmt("%.2f", gap->duration_s) + " s while the others moved (about " +
                 fmt("%.0f", gap->expected_counts - gap->reported_counts) + " of its counts, " +
                 fmt("%.0f", (gap->expected_counts - gap->reported_counts) / limit.counts_per_m * 1e3) +
                 " mm, are missing)";
        f.remedy = "check the mouse's mount height and the floor under it (a seam, a cable, a bump)";
      }
      first = f;
    }
    // Its own speed, sustained over kSpeedWindowReports reports.
    const double limit_counts_per_s = limit.max_speed_mps * limit.counts_per_m;
    double fastest = 0.0;
    std::optional<std::size_t> first_step;
    for (std::size_t k = 0; k < m.peak_counts_per_s.size(); ++k) {
      if (i >= m.peak_counts_per_s[k].size()) continue;
      const double rate = m.peak_counts_per_s[k][i];
      fastest = std::max(fastest, rate);
      if (rate > limit_counts_per_s && !first_step) first_step = k;
    }
    if (first_step) {
      const double at = std::max(0.0, m.steps_begin_s + double(*first_step) * m.step_s);
      if (!first || at < first->at_s) {
        TrackingFault f;
        f.mouse = i;
        f.over_speed = true;
        f.at_s = at;
        f.what = where + mouse_name(in, i) + " went faster than it can track from " + fmt("%.1f", at) + into +
                 ": up to " + fmt("%.2f", fastest / limit.counts_per_m) + " m/s by its own counts, above its tracking limit of " +
                 fmt("%.2f", limit.max_speed_mps) + " m/s (past it a sensor under-reads, then loses track)";
        f.remedy = speed_remedy(limit);
        first = f;
      }
    }
    if (first) out.push_back(*first);
  }
  std::sort(out.begin(), out.end(), [](const TrackingFault& a, const TrackingFault& b) { return a.at_s < b.at_s; });
  return out;
}

}  // namespace odomice::calib
