// SPDX-License-Identifier: MIT
// Cross-checks of the values a person types after a maneuver — a push's
// tape distance, a spin's turns — against what the mice counted, at the
// resolutions known before calibrating. The solver cannot catch a wrong
// distance itself: every resolution scales with it and the residuals stay
// zero (0.65 m typed for a 0.55 m push gives 18 % long positions with
// 0.00 mm residuals), so the check needs an outside scale: the previous
// calibration of the same mouse, else udev's MOUSE_DPI.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "odomice/calibration_solver.hpp"
#include "issue_text.hpp"

namespace odomice {
namespace {

using calib::fmt;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Small spins: 5 % of a quarter turn is within what the counts' own noise
// and a nominal resolution allow; below 10° the check says nothing.
constexpr double kSpinMismatchMinRad = 10.0 * std::numbers::pi / 180.0;

// The previous calibration's model of mouse i: by port, by order where
// there is no port to compare (recordings without udev properties).
const MouseModel* reference_mouse(const CalibrationInput& in, std::size_t i) {
  if (!in.reference) return nullptr;
  for (const MouseModel& r : in.reference->mice)
    if (!r.device.port.empty() && r.device.port == in.mice[i].port) return &r;
  if (in.mice[i].port.empty() && i < in.reference->mice.size()) return &in.reference->mice[i];
  return nullptr;
}

bool is_push(const Maneuver& m) { return m.kind == ManeuverKind::forward || m.kind == ManeuverKind::lateral; }

}  // namespace

std::optional<CountedValue> counted_value(const CalibrationInput& in, const Maneuver& m) {
  if (m.total.size() != in.mice.size()) return std::nullopt;
  if (is_push(m)) {
    // The median over the mice: a lifted or unplugged one (its own issue)
    // must not make a right distance look wrong.
    std::vector<double> moved;
    bool previous = false;
    for (std::size_t i = 0; i < in.mice.size(); ++i) {
      const CountSum& c = m.total[i];
      if (const MouseModel* ref = reference_mouse(in, i)) {
        const Vec2 d = ref->displacement_m(c.dx, c.dy);
        moved.push_back(std::hypot(d.x, d.y));
        previous = true;
      } else if (i < in.mouse_dpi.size() && in.mouse_dpi[i] && *in.mouse_dpi[i] > 0) {
        moved.push_back(std::hypot(c.dx, c.dy) / (*in.mouse_dpi[i] / 0.0254));
      }  // else: a 1000-dpi guess is no check
    }
    if (moved.empty()) return std::nullopt;
    std::nth_element(moved.begin(), moved.begin() + moved.size() / 2, moved.end());
    return CountedValue{moved[moved.size() / 2], previous};
  }
  if (m.kind == ManeuverKind::spin) {
    // Each mouse at the previous calibration's pose: Ω = Σ m × d / Σ |m|².
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < in.mice.size(); ++i) {
      const MouseModel* ref = reference_mouse(in, i);
      if (!ref) continue;
      const Vec2 d = ref->displacement_m(m.total[i].dx, m.total[i].dy);
      num += ref->position_m.x * d.y - ref->position_m.y * d.x;
      den += ref->position_m.x * ref->position_m.x + ref->position_m.y * ref->position_m.y;
    }
    if (den <= 0.0) return std::nullopt;
    return CountedValue{num / den / kTwoPi, true};
  }
  return std::nullopt;
}

std::optional<CalibrationIssue> check_typed_value(const CalibrationInput& in, const Maneuver& m) {
  const std::optional<CountedValue> counted = counted_value(in, m);
  if (!counted) return std::nullopt;
  if (is_push(m)) {
    const double typed = std::abs(m.distance_m);
    if (counted->value <= 0.0 || !std::isfinite(typed) || typed <= 0.0) return std::nullopt;
    const double off = typed / counted->value - 1.0;
    if (std::abs(off) <= kTypedValueTolerance) return std::nullopt;
    const char* scale = counted->from_previous ? "the previous calibration's resolutions" : "udev's MOUSE_DPI";
    // The resolution is counts over the typed length: it is off the other way.
    return CalibrationIssue{
        CalibrationIssueCode::distance_mismatch, m.kind,
        m.origin + ": the " + to_string(m.kind) + " distance typed, " + fmt("%.3f", typed) + " m, is " +
            fmt("%.0f", std::abs(100.0 * off)) + (off > 0 ? " % more" : " % less") + " than the " +
            fmt("%.3f", counted->value) + " m the mice counted (at " + scale +
            "); every resolution and position scales with it: measure the push again and type it in metres"};
  }
  const double given = kTwoPi * m.turns, measured = kTwoPi * counted->value;
  if (std::abs(measured - given) <= std::max(kTypedValueTolerance * std::abs(given), kSpinMismatchMinRad))
    return std::nullopt;
  return CalibrationIssue{CalibrationIssueCode::spin_turns_mismatch, ManeuverKind::spin,
                          m.origin + ": the previous calibration measures this spin as " +
                              fmt("%.3f", counted->value) + " turns, not " + fmt("%g", m.turns) +
                              "; positions scale with the turns given, so check the number of turns and the laser mark"};
}

}  // namespace odomice
