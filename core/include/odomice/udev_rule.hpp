// SPDX-License-Identifier: MIT
// odomice/udev_rule.hpp — a udev rule that hides the calibrated mice from the desktop.
//
// The modern answer to the paper's HAL policy: the mice under the robot must
// never move the cursor. The rule matches each calibrated mouse's USB port
// (MouseModel::device.port, evdev phys without "/inputN", docs/design.md#sources) by
// ATTRS{phys}=="PORT/input*" on its event / mouse nodes, and
//  - sets LIBINPUT_IGNORE_DEVICE=1 (libinput, hence every Wayland compositor
//    and Xorg's libinput driver, skip the device),
//  - unsets ID_INPUT and ID_INPUT_MOUSE (Xorg's and logind's classification),
//  - keeps the `input` group's read access and the "odomice" tag of
//    70-odomice.rules, which only matches while ID_INPUT_MOUSE is still set:
//    the rule is meant for 71-odomice-hide.rules, right after it.
// odomice itself still finds hidden mice: without ID_INPUT, discovery falls
// back to the capability bits (device_discovery.hpp).
//
// The text starts with comments saying how to install and undo it. Mice
// without a port, and the simulator's "sim-N" ports, are listed as comments.
#pragma once

#include <string>

#include "odomice/error.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice {

// Where the generated rule belongs (after the package's 70-odomice.rules).
inline constexpr const char* kUdevHideRulePath = "/etc/udev/rules.d/71-odomice-hide.rules";

// The rule for `calibration`, loaded from `origin` (named in the comments
// and errors). invalid_argument when no mouse has a port a rule can match, or
// a port holds characters a udev pattern cannot (*?[]|" space, control).
Result<std::string> udev_hide_rule(const Calibration& calibration, const std::string& origin);

}  // namespace odomice
