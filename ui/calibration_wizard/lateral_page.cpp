// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/lateral_page.hpp"

namespace odomice::ui {
namespace {

ManeuverSpec lateral_spec() {
  ManeuverSpec s;
  s.step = CalibrationStep::lateral;
  s.title = QObject::tr("Lateral push (optional)");
  s.instructions = QObject::tr(
      "A holonomic robot drives sideways; any other robot is <b>slid sideways by hand</b> along a straightedge "
      "held against its side, without turning. Measure the distance and type it below (before or after Stop); "
      "positive is to the robot's <b>left</b>. "
      "This is the only maneuver that tells each mouse's two axis resolutions apart.");
  s.value_label = QObject::tr("Measured distance (+ left):");
  s.value_default = 0.55;
  s.value_min = -5.0;
  s.value_max = 5.0;
  s.optional = true;
  s.skip_note = QObject::tr(
      "Skip it with Next: then each mouse keeps one resolution for both axes (c_x = c_y), because a robot "
      "that never moves sideways cannot see a stretch of its lateral axis — pushes, spins and driving fit "
      "it equally well. Mice whose two axes differ then carry that error.");
  s.simulate_text = QObject::tr("Simulate the lateral push");
  return s;
}

}  // namespace

LateralPage::LateralPage(CalibrationContext* context, QWidget* parent) : ManeuverPage(context, lateral_spec(), parent) {}

}  // namespace odomice::ui
