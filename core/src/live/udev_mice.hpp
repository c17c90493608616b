// SPDX-License-Identifier: MIT
// udev_mice.hpp — internal: libudev handles and the "is this a mouse" rule,
// shared by discovery (enumeration) and the live reader (hotplug monitor).
#pragma once

#include <libudev.h>

#include <memory>
#include <optional>

#include "odomice/frame.hpp"

namespace odomice::live {

struct UdevDeleter {
  void operator()(udev* u) const { udev_unref(u); }
  void operator()(udev_device* d) const { udev_device_unref(d); }
  void operator()(udev_enumerate* e) const { udev_enumerate_unref(e); }
  void operator()(udev_monitor* m) const { udev_monitor_unref(m); }
};
using UdevPtr = std::unique_ptr<udev, UdevDeleter>;
using UdevDevicePtr = std::unique_ptr<udev_device, UdevDeleter>;
using UdevEnumeratePtr = std::unique_ptr<udev_enumerate, UdevDeleter>;
using UdevMonitorPtr = std::unique_ptr<udev_monitor, UdevDeleter>;

// What udev says about an input event node (`dev` is the eventN device):
// node, name, phys, port, ids, MOUSE_DPI. nullopt when it has no node.
std::optional<DeviceInfo> info_from_udev(udev_device* dev);

// The mouse rule of device_discovery.hpp applied to the eventN device.
bool udev_is_mouse(udev_device* dev);

// False while the eventN's parent inputM (with its capabilities) is not in
// sysfs yet: a hotplug "add" can be seen before the parent's.
bool udev_parent_ready(udev_device* dev);

}  // namespace odomice::live
