// SPDX-License-Identifier: MIT
// odomice/device_discovery.hpp — which input devices are mice, and who they are.
//
// Enumerates /dev/input/event* through libudev (no device is opened, so
// listing works for a user who may not read the nodes). A mouse is a node
// udev tags ID_INPUT_MOUSE (touchpads, tablets, joysticks, pointing sticks
// and keyboards are skipped) whose kernel device has REL_X and REL_Y; with
// no udev properties at all (no udev database, e.g. a container) the
// capability bits alone decide: REL_X + REL_Y + BTN_LEFT, no absolute axes.
//
// Identity (docs/design.md#sources): `port` is evdev phys without its "/inputN", or
// the part after ':' of LIBINPUT_DEVICE_GROUP when phys is empty. It is what
// a calibration matches and what a replugged mouse rebinds by.
//
// Errors opening a node are mapped to one clear line per cause: EACCES names
// the `input` group and the udev rule odomice installs; never a bare errno.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"

namespace odomice {

// Where the package installs packaging/70-odomice.rules.
inline constexpr const char* kUdevRuleInstalledPath = "/usr/lib/udev/rules.d/70-odomice.rules";

// Every mouse on the system, in eventN order. An empty list is not an error.
Result<std::vector<DeviceInfo>> discover_mice();

// What udev knows about one node (e.g. "/dev/input/event5"): not_found when
// udev lists no input device with that node. Does not open the node and does
// not check that it is a mouse.
Result<DeviceInfo> describe_input_node(const std::string& node);

// The default resolution from a udev MOUSE_DPI value ("400@125 *800@125",
// "1000@500", "800"): the entry marked '*', else the first; nullopt when
// the value does not parse.
std::optional<int> parse_mouse_dpi(std::string_view value);

// The error for a failed open()/ioctl on an input node, from errno:
// EACCES/EPERM → permission_denied (input group + udev rule), ENOENT →
// not_found, ENODEV → no_device, EBUSY → busy, anything else → io_error.
// `what` names the operation ("open", "EVIOCGRAB").
Error input_node_error(const std::string& node, int errno_value, std::string_view what);

}  // namespace odomice
