// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/forward_page.hpp"

namespace odomice::ui {
namespace {

ManeuverSpec forward_spec() {
  ManeuverSpec s;
  s.step = CalibrationStep::forward;
  s.title = QObject::tr("Forward push");
  s.instructions = QObject::tr(
      "Put the robot at a start mark with a straightedge (a ruler, a table edge) along its side. "
      "Start recording, push or drive it <b>straight forward</b> along the straightedge without turning, "
      "stop, and measure how far it went (tape measure, same point of the robot). "
      "Type the measured distance below, before or after Stop: the value in the box is the one used. "
      "This gives each mouse's mount angle θ and its resolution.");
  s.value_label = QObject::tr("Measured distance:");
  s.value_default = 0.55;  // the paper's push (Section 5.2)
  s.value_min = -5.0;
  s.value_max = 5.0;
  s.simulate_text = QObject::tr("Simulate the push");
  return s;
}

}  // namespace

ForwardPage::ForwardPage(CalibrationContext* context, QWidget* parent) : ManeuverPage(context, forward_spec(), parent) {}

}  // namespace odomice::ui
