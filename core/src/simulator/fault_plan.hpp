// SPDX-License-Identifier: MIT
// fault_plan.hpp — when each simulated mouse misbehaves, decided before it is polled.
//
// One function, plan_mouse_faults(), decides every fault interval of one
// mouse on a trajectory: its fixed and random lift-offs, the seams of the
// bumpy drive, its over-speed stretches, its USB stalls and the surface
// patches it crosses. The mouse's stream (mouse_stream.hpp) asks the plan
// whether a poll falls inside an interval, and simulated_faults() lists the
// same plan, so the ground truth and the frames agree by construction.
//
// The random draws (lift-offs, stalls) come from their own engines, seeded
// from the run's seed and the mouse, never from the engines of timing, noise
// and dropouts: a mice file without fault keys streams what it always did.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "odomice/simulator.hpp"
#include "trajectory.hpp"

namespace odomice::sim {

// [begin_us, end_us) on the stream clock.
struct TimeInterval {
  std::int64_t begin_us = 0;
  std::int64_t end_us = 0;
};

struct PatchCrossings {
  double scale = 1.0;                  // SurfacePatch::scale
  std::vector<TimeInterval> inside;    // the sensor over the patch
};

struct MouseFaultPlan {
  std::vector<TimeInterval> lifted;      // fixed, random and seams, merged
  std::vector<TimeInterval> over_speed;  // sensor speed above kUnderReadFrom × its limit
  std::vector<TimeInterval> past_limit;  // per over_speed interval, the part past the limit itself
                                         // (empty when the peak stays below it)
  std::vector<TimeInterval> stalled;     // USB stalls, merged
  std::vector<PatchCrossings> patches;   // one per SurfacePatch of the robot

  bool empty() const noexcept;
};

// The sensor under-reads from this fraction of its tracking limit on.
inline constexpr double kUnderReadFrom = 0.9;
// ... by this fraction at the limit (linearly in between).
inline constexpr double kUnderReadAtLimit = 0.05;

// The mat seams of the bumpy drive: world lines x = offset + k·spacing and
// y = offset + k·spacing; a sensor closer than half_width to one is lifted,
// for at most max_lift_s: one that runs along a seam (or stops on it)
// refocuses on the mat beside it after that.
struct SeamGrid {
  double spacing_m = 0.5;
  double offset_m = 0.25;
  double half_width_m = 0.015;
  double max_lift_s = 0.2;
};

// The seams of a scenario, if it has any (only Scenario::bumpy).
bool scenario_has_seams(const SimulationOptions& options) noexcept;
SeamGrid seam_grid(const SimulationOptions& options) noexcept;

// Every fault interval of mouse `mouse` of `robot` on `trajectory` (the one
// build_trajectory(options) gives). Deterministic for options.seed.
MouseFaultPlan plan_mouse_faults(const SimulatedRobot& robot, std::size_t mouse,
                                 const Trajectory& trajectory, const SimulationOptions& options);

// Whether polls at non-decreasing times fall inside a sorted list of
// disjoint intervals; holds an index, not a pointer, so it survives moves.
class IntervalCursor {
 public:
  bool contains(const std::vector<TimeInterval>& intervals, std::int64_t t_us) noexcept {
    while (next_ < intervals.size() && intervals[next_].end_us <= t_us) ++next_;
    return next_ < intervals.size() && intervals[next_].begin_us <= t_us;
  }
  // The interval contains() last found the time in.
  std::size_t index() const noexcept { return next_; }

 private:
  std::size_t next_ = 0;
};

}  // namespace odomice::sim
