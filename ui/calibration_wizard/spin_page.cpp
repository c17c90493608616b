// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/spin_page.hpp"

#include <QVBoxLayout>

#include "calibration_wizard/laser_illustration.hpp"

namespace odomice::ui {
namespace {

ManeuverSpec spin_spec() {
  ManeuverSpec s;
  s.step = CalibrationStep::spin;
  s.title = QObject::tr("Spin");
  s.instructions = QObject::tr(
      "Turn the robot in place about its centre of rotation (a differential drive: the wheel-axle midpoint) "
      "exactly N full turns, timed with a laser pointer as in the pictures: fix the pointer on the robot (1) and "
      "mark its spot on a far wall (2) — the farther the wall, the more precise: 0.1° is 5 mm at 3 m. "
      "Start recording, turn just under N turns (3), finish slowly by hand until the spot is back on the mark "
      "(4), then stop recording. This gives each mouse's position.");
  s.value_label = QObject::tr("Full turns N:");
  s.value_default = 1.0;
  s.value_min = 0.25;
  s.value_max = 20.0;
  s.decimals = 2;
  s.value_suffix = QString();
  s.has_direction = true;
  s.simulate_text = QObject::tr("Simulate the spin");
  return s;
}

}  // namespace

SpinPage::SpinPage(CalibrationContext* context, QWidget* parent) : ManeuverPage(context, spin_spec(), parent) {
  pictures_ = new LaserIllustration(this);
  pictures_->setObjectName(QStringLiteral("laser_steps"));
  extraArea()->addWidget(pictures_);
  valueChanged();
}

void SpinPage::valueChanged() { pictures_->setTurns(value()); }

}  // namespace odomice::ui
