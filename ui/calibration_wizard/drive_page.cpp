// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/drive_page.hpp"

namespace odomice::ui {
namespace {

ManeuverSpec drive_spec() {
  ManeuverSpec s;
  s.step = CalibrationStep::drive;
  s.title = QObject::tr("Free drive (optional)");
  s.instructions = QObject::tr(
      "Drive freely for about a minute: arcs in both directions, a figure eight, some straight bits. "
      "Nothing needs measuring — all mice sit on one rigid robot, so at every moment they must agree on one "
      "motion. The results page shows the residual the solved parameters leave on this drive: a consistency "
      "check of the whole calibration.");
  s.optional = true;
  s.skip_note = QObject::tr("Skip it with Next: the calibration is complete without it.");
  s.simulate_text = QObject::tr("Simulate a drive of arcs");
  s.simulated_duration_s = 30.0;
  return s;
}

}  // namespace

DrivePage::DrivePage(CalibrationContext* context, QWidget* parent) : ManeuverPage(context, drive_spec(), parent) {}

}  // namespace odomice::ui
