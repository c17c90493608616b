// SPDX-License-Identifier: MIT
// mouse_stream.hpp — one simulated mouse polled over a trajectory.
//
// Turns the robot's motion into the reports one mouse sends: its sensor's
// robot-frame displacement (exact per trajectory segment), converted to
// counts by MouseModel::counts_for() times the surface scale and the mouse's
// scale_error, plus a random-walk count noise, quantised at every USB poll
// with the remainder carried. Its fault plan (fault_plan.hpp) says when it
// is lifted, too fast, stalled or over a surface patch. See simulator.hpp
// for the models.
#pragma once

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "odomice/frame.hpp"
#include "fault_plan.hpp"
#include "odomice/simulator.hpp"
#include "trajectory.hpp"

namespace odomice::sim {

class MouseStream {
 public:
  static constexpr std::int64_t kDone = std::numeric_limits<std::int64_t>::max();

  // `trajectory` must outlive the stream.
  MouseStream(const SimulatedMouse& mouse, double surface_scale, const Trajectory& trajectory,
              bool count_noise, std::uint64_t seed, DeviceIndex index, MouseFaultPlan faults = {});

  // Stamp of the next poll, kDone after the last one.
  std::int64_t next_t_us() const noexcept { return next_t_us_; }

  // Performs the next poll. Returns true and fills `out` when the mouse
  // sends a report (counts not (0, 0) and the report not dropped).
  bool poll(Frame& out);

 private:
  void schedule_next();

  struct SegmentCounts {
    double base_x, base_y;  // cumulative counts at the segment's start
    double rate_x, rate_y;  // counts per unit of the segment's progress
    double base_path_m;     // sensor path length at the segment's start
    double path_rate_m;     // sensor path per unit of progress
  };

  // The fraction of this poll's motion the sensor registers (1 without
  // faults); `lost_track` when it registers none: lifted, or past its limit.
  double tracked_fraction(std::int64_t t_us, const Segment& seg, const SegmentCounts& sc,
                          double t_s, bool& lost_track);

  const std::vector<Segment>& segments_;
  std::vector<SegmentCounts> counts_;
  std::size_t segment_ = 0;

  DeviceIndex index_;
  double period_s_;
  double phase_s_;
  double jitter_s_;
  double t_first_s_;
  std::int64_t t_end_us_;
  std::int64_t poll_ = -1;
  std::int64_t next_t_us_ = kDone;

  bool count_noise_;
  double noise_x_per_sqrt_m_;  // counts std-dev per sqrt(path metre), REL_X
  double noise_y_per_sqrt_m_;
  double noise_x_ = 0.0, noise_y_ = 0.0;  // accumulated noise, counts
  double last_path_m_ = 0.0;
  double dropout_probability_;

  std::int64_t sent_x_ = 0, sent_y_ = 0;  // integer counts already reported (or lost)

  // Faults: lost_ is the motion the sensor did not register (lifted, past
  // its limit, under-read, a patch's scale), subtracted from the ideal
  // counts; it stays exactly 0 without faults, so those streams do not change.
  MouseFaultPlan faults_;
  bool has_faults_;
  double max_speed_mps_;
  IntervalCursor lifted_, over_speed_, stalled_;
  std::vector<IntervalCursor> patches_;
  double lost_x_ = 0.0, lost_y_ = 0.0;
  double last_ideal_x_ = 0.0, last_ideal_y_ = 0.0;

  std::mt19937_64 timing_rng_, noise_rng_, dropout_rng_;
  // One distribution per engine: normal_distribution caches a second draw.
  std::normal_distribution<double> timing_gauss_{0.0, 1.0}, noise_gauss_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace odomice::sim
