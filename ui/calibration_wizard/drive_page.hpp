// SPDX-License-Identifier: GPL-3.0-or-later
// The free drive (optional): arcs or a figure eight; every step is one
// rigid-body constraint, and its residual checks the whole calibration.
#pragma once

#include "calibration_wizard/maneuver_page.hpp"

namespace odomice::ui {

class DrivePage : public ManeuverPage {
 public:
  explicit DrivePage(CalibrationContext* context, QWidget* parent = nullptr);
};

}  // namespace odomice::ui
