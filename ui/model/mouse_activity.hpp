// SPDX-License-Identifier: GPL-3.0-or-later
// MouseActivity: per calibrated mouse, the report rate and whether it is the
// only one moving — what lets a user lift one mouse, rub it on the table and
// see its row light up ("which one is which?"). Fed with the per-batch frame
// counts of StepBatch, windowed on the stream's clock (not wall time, so a
// replay at 16× shows the recorded rates).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "model/step_batch.hpp"

namespace odomice::ui {

class MouseActivity {
 public:
  static constexpr double kRateWindowS = 1.0;    // report rate over the last second
  static constexpr double kAloneWindowS = 0.5;   // "moving alone" over the last half second
  static constexpr double kAloneMinCounts = 20;  // a deliberate push, not sensor jitter
  static constexpr double kAloneOthersFraction = 0.1;  // the others moved < 10 % of it
  // A mouse that sent nothing for longer than this has no current state:
  // its last health and rate are history (a still mouse sends nothing, a
  // 125 Hz mouse in motion reports every 8 ms).
  static constexpr double kNoDataAfterS = 0.5;

  void reset(std::size_t mouse_count);
  void add(const StepBatch& batch);

  std::size_t mouse_count() const { return mouse_count_; }
  double rate_hz(std::size_t mouse) const;
  bool moving_alone(std::size_t mouse) const;
  // Seconds since the mouse's last report at stream time `now_us` (since the
  // run's first frame when it never reported; 0 before any frame).
  double silent_for_s(std::size_t mouse, std::int64_t now_us) const;
  bool no_data(std::size_t mouse, std::int64_t now_us) const { return silent_for_s(mouse, now_us) > kNoDataAfterS; }

 private:
  struct Sample {
    std::int64_t t_us;
    std::vector<std::uint64_t> frames;
    std::vector<double> counts;
  };
  double counts_since(std::size_t mouse, std::int64_t since_us) const;

  std::size_t mouse_count_ = 0;
  std::deque<Sample> samples_;
  std::int64_t first_us_ = -1;
  std::vector<std::int64_t> last_report_us_;  // -1: none yet
};

}  // namespace odomice::ui
