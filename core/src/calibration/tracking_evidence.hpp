// SPDX-License-Identifier: MIT
// tracking_evidence.hpp — from one maneuver's frames to the evidence that a
// mouse did not track (Maneuver::gaps, Maneuver::peak_counts_per_s), for
// ManeuverRecorder::finish(). Resolution-free: the solver judges it
// (tracking_check.cpp). Issue "Mice that fail the way real mice fail".
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "odomice/calibration_solver.hpp"

namespace odomice::calib {

// The counts of one frame and the time over which they accrued (µs),
// as the recorder's time alignment has them.
struct Interval {
  double begin_us, end_us, dx, dy;
};

// Per mouse: its intervals (in time order) and its report period.
struct MouseReports {
  std::vector<Interval> intervals;
  double period_us = 8'000.0;
};

// Silences of a mouse while the others moved, in time order, looked for
// between start_us and end_us (the maneuver's first and last counts);
// TrackingGap::begin_s is counted from start_us.
std::vector<TrackingGap> find_tracking_gaps(const std::vector<MouseReports>& mice, double start_us,
                                            double end_us);

// [step][mouse] peak own count rates on the grid (steps_begin_us, step_us, n_steps).
std::vector<std::vector<double>> peak_count_rates(const std::vector<MouseReports>& mice, double steps_begin_us,
                                                  double step_us, std::size_t n_steps);

}  // namespace odomice::calib
