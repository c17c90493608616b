// SPDX-License-Identifier: GPL-3.0-or-later
// The lateral push (optional): the only maneuver that separates a mouse's
// two axis resolutions (docs/design.md#why-a-lateral-push).
#pragma once

#include "calibration_wizard/maneuver_page.hpp"

namespace odomice::ui {

class LateralPage : public ManeuverPage {
 public:
  explicit LateralPage(CalibrationContext* context, QWidget* parent = nullptr);
};

}  // namespace odomice::ui
