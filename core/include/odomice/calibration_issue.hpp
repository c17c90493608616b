// SPDX-License-Identifier: MIT
// odomice/calibration_issue.hpp — what the calibration solver says about its
// input: a warning next to a usable calibration, or the reason it gave none.
//
// Every issue carries a code from the one enum below (its stable name from
// to_string(), cf. libsigrok's sr_error_code and sr_strerror_name), the
// maneuver it concerns (none for the mice layout or the fit as a whole) and
// a message for a person: written for a student, naming the recording and
// mouse and what to check, never a CLI flag. Applications decide from the
// code and the maneuver (which step to redo, whether retyping a measured
// value is enough); the message is only shown, and may be reworded freely.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "odomice/maneuver_kind.hpp"

namespace odomice {

enum class CalibrationIssueCode {
  // Solve errors: no calibration (solve_calibration fails with the message).
  no_mice,                // nothing to calibrate
  mouse_dpi_count,        // the udev DPI list is neither empty nor one per mouse
  wrong_mouse_count,      // a maneuver's counts are for another number of mice
  bad_distance,           // a push's measured distance is zero or not finite
  bad_turns,              // the spin's number of turns is zero or not finite
  missing_forward,        // no forward push
  missing_spin,           // no spin
  silent_in_forward,      // a mouse sent (almost) nothing during the forward push
  lifted_in_required,     // the only forward push / spin: a mouse lifted off (not usable)
  over_speed_in_required, // the only forward push / spin: a mouse exceeded its tracking speed
  // Warnings: a calibration, with something to check.
  silent_mouse,           // a mouse was silent in a lateral push or drive (left out there)
  mouse_at_spin_centre,   // a mouse barely moved in the spin (at the centre, or lifted)
  axes_tied,              // no lateral push: c_x = c_y was enforced
  undetermined,           // some parameters are not determined (σ unknown)
  one_mouse,              // rotation cannot be measured while tracking
  two_mice,               // a faulty mouse cannot be detected
  collinear_mice,         // the mice are (nearly) on one line
  crooked_push,           // a push was not straight
  lifted_mouse,           // a mouse lifted off in a maneuver: that maneuver is not used
  over_speed_mouse,       // a mouse exceeded its tracking speed: that maneuver is not used
  spin_turns_mismatch,    // the previous calibration measures other turns than given
  dpi_mismatch,           // a fitted resolution is far off udev's MOUSE_DPI
  distance_mismatch,      // a push's typed distance is > 5 % off what its counts give (previous / nominal resolution)
};

// Stable lower-case name of the code, e.g. "crooked_push".
const char* to_string(CalibrationIssueCode code) noexcept;

// True for the codes that stop a solve (the first group above).
bool is_solve_error(CalibrationIssueCode code) noexcept;

struct CalibrationIssue {
  CalibrationIssueCode code = CalibrationIssueCode::undetermined;
  std::optional<ManeuverKind> maneuver;  // the maneuver concerned; none: layout or the whole fit
  std::string message;                   // for people: shown, logged, written to files
  // The mouse (index into CalibrationInput::mice) and the moment (seconds
  // after the maneuver's first frame) an issue is about, where it has them
  // (lifted / over-speed mice).
  std::optional<std::size_t> mouse = std::nullopt;
  std::optional<double> at_s = std::nullopt;
};

}  // namespace odomice
