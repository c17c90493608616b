// SPDX-License-Identifier: GPL-3.0-or-later
// HealthSpans: each mouse's health over stream time as spans of one state —
// what the health timeline draws. Consecutive steps in the same state merge
// into one span, so memory grows with the changes of state, not with the
// steps (an hour of a healthy mouse is one span). A gap in the steps longer
// than a step (a recording with no frames for a while) ends a span: the
// timeline shows no state where the estimator said nothing.
// Plain data, no Qt; filled by the view from TrackHistory's series.
#pragma once

#include <cstddef>
#include <vector>

#include "odomice/estimator.hpp"

namespace odomice::ui {

struct HealthSpan {
  double start_s = 0.0;  // stream time, the start of the first step
  double end_s = 0.0;    // the end of the last step
  MouseHealth health = MouseHealth::ok;
};

class HealthSpans {
 public:
  void reset(std::size_t mice);
  // Step (end_s − duration_s, end_s] of `mouse` was in state `health`.
  void append(std::size_t mouse, double end_s, double duration_s, MouseHealth health);

  std::size_t mouse_count() const { return spans_.size(); }
  const std::vector<HealthSpan>& spans(std::size_t mouse) const { return spans_[mouse]; }
  std::size_t span_count() const;  // all mice together
  // The span of `mouse` holding stream time t_s (nullptr: none).
  const HealthSpan* at(std::size_t mouse, double t_s) const;

 private:
  std::vector<std::vector<HealthSpan>> spans_;
};

// Which of two states a pixel too narrow for both shows: the more severe
// (removed > dropped > silent > saturated > noisy > outlier > ok, the
// estimator's order when several apply).
int severity(MouseHealth health) noexcept;

}  // namespace odomice::ui
