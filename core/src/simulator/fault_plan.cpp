// SPDX-License-Identifier: MIT
#include "fault_plan.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "seeds.hpp"

namespace odomice::sim {
namespace {

std::int64_t to_us(double t_s) { return static_cast<std::int64_t>(std::llround(t_s * 1e6)); }

// Sorts and joins overlapping or touching intervals; drops empty ones.
std::vector<TimeInterval> merged(std::vector<TimeInterval> v) {
  std::erase_if(v, [](const TimeInterval& i) { return i.end_us <= i.begin_us; });
  std::sort(v.begin(), v.end(),
            [](const TimeInterval& a, const TimeInterval& b) { return a.begin_us < b.begin_us; });
  std::vector<TimeInterval> out;
  for (const TimeInterval& i : v) {
    if (!out.empty() && i.begin_us <= out.back().end_us)
      out.back().end_us = std::max(out.back().end_us, i.end_us);
    else
      out.push_back(i);
  }
  return out;
}

// The sensor's displacement per unit of a segment's progress, robot frame.
Vec2 sensor_direction(const Segment& seg, const Vec2& m) {
  const StepTwist& u = seg.direction;
  return Vec2{u.vx_m - u.omega_rad * m.y, u.vy_m + u.omega_rad * m.x};
}

Vec2 sensor_in_world(const Trajectory& tr, const Vec2& m, std::int64_t t_us) {
  const Pose2 p = tr.pose_at(static_cast<double>(t_us) * 1e-6);
  const double c = std::cos(p.phi_rad), s = std::sin(p.phi_rad);
  return Vec2{p.x_m + c * m.x - s * m.y, p.y_m + s * m.x + c * m.y};
}

// Where the sensor's world position is inside a region, to the µs. The
// region also gives a lower bound of the distance from a point to its edge:
// the sensor, no faster than the segment's peak speed, cannot cross the edge
// before it has gone that far, so the next sample is that far ahead (at
// least kMinCrossingStepM; once per idle segment: the sensor does not move).
// Each change is refined by bisection. Only a region grazed for less than
// kMinCrossingStepM of path can be missed; seams and patches are cm wide.
constexpr double kMinCrossingStepM = 1e-3;

template <class Region>
std::vector<TimeInterval> crossings(const Trajectory& tr, const Vec2& m, const Region& region) {
  std::vector<TimeInterval> out;
  const auto& segments = tr.segments();
  if (segments.empty()) return out;
  auto at = [&](std::int64_t t_us) { return region.inside(sensor_in_world(tr, m, t_us)); };
  std::int64_t t_us = to_us(tr.t_start_s());
  bool in = at(t_us);
  if (in) out.push_back(TimeInterval{t_us, t_us});
  for (const Segment& seg : segments) {
    const std::int64_t end_us = to_us(seg.t_end_s());
    const Vec2 d = sensor_direction(seg, m);
    const double peak_speed_m_s = std::hypot(d.x, d.y) * seg.profile.peak;
    while (t_us < end_us) {
      std::int64_t step_us = end_us - t_us;
      if (peak_speed_m_s > 0.0) {
        const double ahead_m = std::max(kMinCrossingStepM, region.edge_distance_m(sensor_in_world(tr, m, t_us)));
        step_us = std::clamp<std::int64_t>(to_us(ahead_m / peak_speed_m_s), 1, step_us);
      }
      const std::int64_t next_us = t_us + step_us;
      if (at(next_us) != in) {
        std::int64_t lo = t_us, hi = next_us;  // at(lo) == in, at(hi) != in
        while (hi - lo > 1) {
          const std::int64_t mid = lo + (hi - lo) / 2;
          (at(mid) == in ? lo : hi) = mid;
        }
        in = !in;
        if (in)
          out.push_back(TimeInterval{hi, hi});
        else
          out.back().end_us = hi;
      }
      t_us = next_us;
    }
  }
  if (in) out.back().end_us = t_us + 1;  // still inside at the very end
  return out;
}

// Within half_width of a line x = offset + k·spacing or y = offset + k·spacing.
struct SeamBands {
  SeamGrid grid;
  double off_line_m(double v) const { return std::abs(std::remainder(v - grid.offset_m, grid.spacing_m)); }
  bool inside(Vec2 p) const { return off_line_m(p.x) <= grid.half_width_m || off_line_m(p.y) <= grid.half_width_m; }
  double edge_distance_m(Vec2 p) const {
    return std::min(std::abs(off_line_m(p.x) - grid.half_width_m), std::abs(off_line_m(p.y) - grid.half_width_m));
  }
};

struct PatchRegion {
  SurfacePatch patch;
  bool inside(Vec2 p) const {
    return p.x >= patch.x_min_m && p.x <= patch.x_max_m && p.y >= patch.y_min_m && p.y <= patch.y_max_m;
  }
  double edge_distance_m(Vec2 p) const {
    const double dx_in = std::min(p.x - patch.x_min_m, patch.x_max_m - p.x);
    const double dy_in = std::min(p.y - patch.y_min_m, patch.y_max_m - p.y);
    if (dx_in >= 0.0 && dy_in >= 0.0) return std::min(dx_in, dy_in);
    return std::max(-dx_in, -dy_in);  // outside: at least the larger gap along one axis
  }
};

// Sensor speed above kUnderReadFrom × the limit, and the part of it above
// the limit itself: the speed is the sensor's path rate times the
// trapezoid's speed, so the crossings are exact. Every segment starts and
// ends at rest, so the intervals are disjoint and in order as they come.
void over_speed(const Trajectory& tr, const Vec2& m, double max_speed_mps, MouseFaultPlan& plan) {
  if (!(max_speed_mps > 0.0)) return;
  for (const Segment& seg : tr.segments()) {
    const Vec2 d = sensor_direction(seg, m);
    const double rate_m = std::hypot(d.x, d.y);
    if (!(rate_m > 0.0) || seg.profile.length <= 0.0) continue;
    auto above = [&](double fraction) {  // where the speed exceeds fraction × the limit
      const double threshold = fraction * max_speed_mps / rate_m;  // in progress per second
      if (!(seg.profile.peak > threshold)) return TimeInterval{};
      const double t_up_s = threshold / seg.profile.accel;  // on the ramp up, and as long before the end
      return TimeInterval{to_us(seg.t_start_s + t_up_s), to_us(seg.t_start_s + seg.profile.duration_s() - t_up_s)};
    };
    const TimeInterval under = above(kUnderReadFrom);
    if (under.end_us <= under.begin_us) continue;
    plan.over_speed.push_back(under);
    plan.past_limit.push_back(above(1.0));
  }
}

// The stretches in which the robot drives (segments with motion), for
// lift-offs that happen only while it moves.
struct DrivingTime {
  std::vector<const Segment*> driving;
  double total_s = 0.0;

  explicit DrivingTime(const Trajectory& tr) {
    for (const Segment& seg : tr.segments())
      if (seg.profile.length > 0.0) {
        driving.push_back(&seg);
        total_s += seg.profile.duration_s();
      }
  }
  // The stream time at `tau_s` of driving (tau_s < total_s).
  double stream_time(double tau_s) const {
    for (const Segment* seg : driving) {
      if (tau_s < seg->profile.duration_s()) return seg->t_start_s + tau_s;
      tau_s -= seg->profile.duration_s();
    }
    return driving.empty() ? 0.0 : driving.back()->t_end_s();
  }
};

// A Poisson process of rate `rate_hz` over `span_s`, each event lasting
// `duration(engine)`: the one function behind both the stream and the truth.
template <class Duration, class ToStream>
std::vector<TimeInterval> poisson_intervals(std::uint64_t seed, double rate_hz, double span_s,
                                            Duration duration, ToStream to_stream) {
  std::vector<TimeInterval> out;
  if (!(rate_hz > 0.0) || !(span_s > 0.0)) return out;
  std::mt19937_64 engine(seed);
  std::exponential_distribution<double> gap(rate_hz);
  for (double tau = gap(engine); tau < span_s; tau += gap(engine)) {
    const double begin_s = to_stream(tau);
    out.push_back(TimeInterval{to_us(begin_s), to_us(begin_s + duration(engine))});
  }
  return out;
}

}  // namespace

bool MouseFaultPlan::empty() const noexcept {
  return lifted.empty() && over_speed.empty() && stalled.empty() &&
         std::all_of(patches.begin(), patches.end(),
                     [](const PatchCrossings& p) { return p.inside.empty(); });
}

bool scenario_has_seams(const SimulationOptions& options) noexcept {
  return options.scenario == Scenario::bumpy;
}

SeamGrid seam_grid(const SimulationOptions& options) noexcept {
  SeamGrid grid;
  grid.spacing_m = options.seam_spacing_m;
  grid.half_width_m = options.seam_half_width_m;
  grid.offset_m = 0.5 * options.seam_spacing_m;  // the robot starts between seams
  return grid;
}

MouseFaultPlan plan_mouse_faults(const SimulatedRobot& robot, std::size_t mouse,
                                 const Trajectory& tr, const SimulationOptions& options) {
  const SimulatedMouse& sm = robot.mice[mouse];
  const Vec2 m = sm.truth.position_m;
  MouseFaultPlan plan;

  std::vector<TimeInterval> lifted;
  for (const LiftOff& l : sm.lift_offs)
    lifted.push_back(TimeInterval{to_us(l.t_s), to_us(l.t_s + l.duration_s)});
  const DrivingTime driving(tr);
  const double min_s = sm.lift_off_min_s, max_s = sm.lift_off_max_s;
  for (const TimeInterval& i : poisson_intervals(
           fault_seed(options.seed, mouse, FaultStream::lift_offs), sm.lift_off_rate_hz, driving.total_s,
           [&](std::mt19937_64& e) { return std::uniform_real_distribution<double>(min_s, max_s)(e); },
           [&](double tau) { return driving.stream_time(tau); }))
    lifted.push_back(i);
  if (scenario_has_seams(options)) {
    const SeamBands seams{seam_grid(options)};
    const std::int64_t max_us = to_us(seams.grid.max_lift_s);
    for (TimeInterval i : crossings(tr, m, seams)) {
      i.end_us = std::min(i.end_us, i.begin_us + max_us);
      lifted.push_back(i);
    }
  }
  plan.lifted = merged(std::move(lifted));

  over_speed(tr, m, sm.max_speed_mps, plan);

  const double stall_s = sm.stall_s;
  const double t0_s = tr.t_start_s();
  plan.stalled = merged(poisson_intervals(
      fault_seed(options.seed, mouse, FaultStream::stalls), sm.stall_rate_hz, tr.t_end_s() - t0_s,
      [&](std::mt19937_64&) { return stall_s; }, [&](double tau) { return t0_s + tau; }));

  for (const SurfacePatch& p : robot.surface_patches) {
    PatchCrossings c;
    c.scale = p.scale;
    c.inside = crossings(tr, m, PatchRegion{p});
    plan.patches.push_back(std::move(c));
  }
  return plan;
}

}  // namespace odomice::sim
