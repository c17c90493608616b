// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/issue_advice.hpp"

namespace odomice::ui {
namespace {

IssueRemedy remedy_of(CalibrationIssueCode code) {
  using C = CalibrationIssueCode;
  switch (code) {
    // A value the user typed after the recording: correcting it is enough.
    // A resolution far off udev's DPI or a spin the previous calibration
    // measures otherwise is most often a mistyped distance or N.
    case C::bad_distance:
    case C::bad_turns:
    case C::dpi_mismatch:
    case C::distance_mismatch:
    case C::spin_turns_mismatch:
      return IssueRemedy::correct_value;
    // What the mice sent is unusable or was missing.
    case C::wrong_mouse_count:
    case C::missing_forward:
    case C::missing_spin:
    case C::silent_in_forward:
    case C::lifted_in_required:
    case C::over_speed_in_required:
    case C::lifted_mouse:
    case C::over_speed_mouse:
    case C::silent_mouse:
    case C::mouse_at_spin_centre:
    case C::crooked_push:
      return IssueRemedy::record_again;
    // Hardware or a choice (a skipped lateral push): no step to redo.
    case C::no_mice:
    case C::mouse_dpi_count:
    case C::axes_tied:
    case C::undetermined:
    case C::one_mouse:
    case C::two_mice:
    case C::collinear_mice:
      return IssueRemedy::none;
  }
  return IssueRemedy::none;
}

std::optional<CalibrationStep> step_for(CalibrationIssueCode code, std::optional<ManeuverKind> maneuver) {
  using C = CalibrationIssueCode;
  if (maneuver) return step_of(*maneuver);
  switch (code) {
    case C::no_mice:
    case C::mouse_dpi_count:
    case C::one_mouse:
    case C::two_mice:
    case C::collinear_mice:
      return CalibrationStep::choose_mice;  // which mice, and where they sit
    default:
      return std::nullopt;
  }
}

}  // namespace

IssueAdvice adviceFor(CalibrationIssueCode code, std::optional<ManeuverKind> maneuver) {
  const std::optional<CalibrationStep> step = step_for(code, maneuver);
  // Only a maneuver step can be redone; the Mice page only shows advice.
  return IssueAdvice{step, step && maneuver_of(*step) ? remedy_of(code) : IssueRemedy::none};
}

}  // namespace odomice::ui
