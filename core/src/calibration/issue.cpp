// SPDX-License-Identifier: MIT
// Names of the calibration issue codes. to_string has no default: a code
// added to the enum without a name here is a -Wswitch warning.
#include "odomice/calibration_issue.hpp"

namespace odomice {

const char* to_string(CalibrationIssueCode code) noexcept {
  using C = CalibrationIssueCode;
  switch (code) {
    case C::no_mice: return "no_mice";
    case C::mouse_dpi_count: return "mouse_dpi_count";
    case C::wrong_mouse_count: return "wrong_mouse_count";
    case C::bad_distance: return "bad_distance";
    case C::bad_turns: return "bad_turns";
    case C::missing_forward: return "missing_forward";
    case C::missing_spin: return "missing_spin";
    case C::silent_in_forward: return "silent_in_forward";
    case C::lifted_in_required: return "lifted_in_required";
    case C::over_speed_in_required: return "over_speed_in_required";
    case C::silent_mouse: return "silent_mouse";
    case C::mouse_at_spin_centre: return "mouse_at_spin_centre";
    case C::axes_tied: return "axes_tied";
    case C::undetermined: return "undetermined";
    case C::one_mouse: return "one_mouse";
    case C::two_mice: return "two_mice";
    case C::collinear_mice: return "collinear_mice";
    case C::crooked_push: return "crooked_push";
    case C::lifted_mouse: return "lifted_mouse";
    case C::over_speed_mouse: return "over_speed_mouse";
    case C::spin_turns_mismatch: return "spin_turns_mismatch";
    case C::dpi_mismatch: return "dpi_mismatch";
    case C::distance_mismatch: return "distance_mismatch";
  }
  return "unknown";
}

bool is_solve_error(CalibrationIssueCode code) noexcept {
  using C = CalibrationIssueCode;
  switch (code) {
    case C::no_mice:
    case C::mouse_dpi_count:
    case C::wrong_mouse_count:
    case C::bad_distance:
    case C::bad_turns:
    case C::missing_forward:
    case C::missing_spin:
    case C::silent_in_forward:
    case C::lifted_in_required:
    case C::over_speed_in_required:
      return true;
    default:
      return false;
  }
}

}  // namespace odomice
