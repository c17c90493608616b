// SPDX-License-Identifier: GPL-3.0-or-later
// The forward push: θ of every mouse and its resolution along the push.
#pragma once

#include "calibration_wizard/maneuver_page.hpp"

namespace odomice::ui {

class ForwardPage : public ManeuverPage {
 public:
  explicit ForwardPage(CalibrationContext* context, QWidget* parent = nullptr);
};

}  // namespace odomice::ui
