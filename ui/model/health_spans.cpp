// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/health_spans.hpp"

#include <algorithm>

namespace odomice::ui {

void HealthSpans::reset(std::size_t mice) { spans_.assign(mice, {}); }

void HealthSpans::append(std::size_t mouse, double end_s, double duration_s, MouseHealth health) {
  if (mouse >= spans_.size()) return;
  auto& spans = spans_[mouse];
  const double start_s = end_s - std::max(duration_s, 0.0);
  // Steps tile the stream time; half a step of slack absorbs rounding of
  // the µs-stamped step ends.
  const double slack_s = 0.5 * std::max(duration_s, 1e-6);
  if (!spans.empty() && spans.back().health == health && start_s <= spans.back().end_s + slack_s &&
      end_s >= spans.back().end_s) {
    spans.back().end_s = end_s;
    return;
  }
  spans.push_back({start_s, end_s, health});
}

std::size_t HealthSpans::span_count() const {
  std::size_t n = 0;
  for (const auto& s : spans_) n += s.size();
  return n;
}

const HealthSpan* HealthSpans::at(std::size_t mouse, double t_s) const {
  if (mouse >= spans_.size()) return nullptr;
  const auto& spans = spans_[mouse];
  // The first span ending at or after t_s; it holds t_s when it starts before.
  const auto it = std::lower_bound(spans.begin(), spans.end(), t_s,
                                   [](const HealthSpan& s, double t) { return s.end_s < t; });
  if (it == spans.end() || it->start_s > t_s) return nullptr;
  return &*it;
}

int severity(MouseHealth health) noexcept {
  switch (health) {
    case MouseHealth::ok: return 0;
    case MouseHealth::outlier: return 1;
    case MouseHealth::noisy: return 2;
    case MouseHealth::saturated: return 3;
    case MouseHealth::silent: return 4;
    case MouseHealth::dropped: return 5;
    case MouseHealth::removed: return 6;
  }
  return 0;
}

}  // namespace odomice::ui
