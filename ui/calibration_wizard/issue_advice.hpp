// SPDX-License-Identifier: GPL-3.0-or-later
// What a calibration issue (a solver warning or solve error) asks of the
// wizard's user: which step it belongs to and whether that step needs a
// redo — decided from the issue's code and maneuver only. The text is for
// reading; rewording it changes nothing here.
#pragma once

#include <optional>

#include "odomice/calibration_issue.hpp"
#include "odomice/calibration_steps.hpp"

namespace odomice::ui {

enum class IssueRemedy {
  none,          // advice: nothing in the wizard to redo (the layout, a skipped step)
  record_again,  // the recording itself is wrong: redo it
  correct_value  // the typed distance / turns is the first suspect: retype it (the recording stays)
};

struct IssueAdvice {
  std::optional<CalibrationStep> step;  // the page it belongs to; none: the whole fit
  IssueRemedy remedy = IssueRemedy::none;
  bool needsRedo() const { return step && remedy != IssueRemedy::none; }
};

IssueAdvice adviceFor(CalibrationIssueCode code, std::optional<ManeuverKind> maneuver);
inline IssueAdvice adviceFor(const CalibrationIssue& issue) { return adviceFor(issue.code, issue.maneuver); }

}  // namespace odomice::ui
