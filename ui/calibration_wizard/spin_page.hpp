// SPDX-License-Identifier: GPL-3.0-or-later
// The spin: N turns about the robot's centre of rotation, timed with the
// paper's laser-pointer procedure (Section 5.3), four illustrated steps.
// Gives every mouse's position.
#pragma once

#include "calibration_wizard/maneuver_page.hpp"

namespace odomice::ui {

class LaserIllustration;

class SpinPage : public ManeuverPage {
 public:
  explicit SpinPage(CalibrationContext* context, QWidget* parent = nullptr);

 protected:
  void valueChanged() override;

 private:
  LaserIllustration* pictures_;
};

}  // namespace odomice::ui
