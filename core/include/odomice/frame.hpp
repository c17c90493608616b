// SPDX-License-Identifier: MIT
// odomice/frame.hpp — the stream every source produces and every consumer reads.
//
// One motion Frame is the sum of REL_X / REL_Y values a device reported
// between two SYN_REPORTs, stamped with the kernel time of that SYN_REPORT.
// Markers share the stream: a device appeared, vanished, or the kernel
// dropped events (SYN_DROPPED). Frames of one device are in non-decreasing
// time order; recordings and the simulator are in time order across devices
// too, a live source nearly so (see source.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace odomice {

using DeviceIndex = std::uint16_t;

enum class FrameKind : std::uint8_t {
  motion,          // dx/dy hold the counts summed since the previous SYN_REPORT
  device_added,    // the device (re)appeared; dx = dy = 0
  device_removed,  // the device is gone (unplugged); dx = dy = 0
  dropped,         // SYN_DROPPED: the kernel lost events; motion is missing
};

const char* to_string(FrameKind kind) noexcept;

struct Frame {
  std::int64_t t_us = 0;  // timestamp in µs on the source's clock
                          // (CLOCK_MONOTONIC for live mice, file time for replay)
  DeviceIndex device = 0; // index into Source::devices()
  FrameKind kind = FrameKind::motion;
  std::int32_t dx = 0;    // summed REL_X counts (> 0: sensor moved to the mouse's right)
  std::int32_t dy = 0;    // summed REL_Y counts (> 0: sensor moved toward the mouse's tail)

  friend bool operator==(const Frame&, const Frame&) = default;
};

// What we know about one input device. `port` is its stable identity.
struct DeviceInfo {
  std::string node;   // e.g. /dev/input/event5 (may be empty for files)
  std::string name;   // kernel device name
  std::string phys;   // evdev phys, e.g. usb-0000:00:14.0-1/input0
  std::string port;   // stable USB port path, e.g. usb-0000:00:14.0-1
  std::uint16_t bustype = 0;
  std::uint16_t vendor = 0;
  std::uint16_t product = 0;
  std::uint16_t version = 0;
  std::optional<int> mouse_dpi;  // udev MOUSE_DPI (default resolution) when known
  // Whether the device declares both REL_X and REL_Y (a recording lists each
  // device's event codes: a keyboard recorded beside the mice does not);
  // nullopt when the source does not say (live sources open only mice).
  std::optional<bool> reports_rel_xy;

  friend bool operator==(const DeviceInfo&, const DeviceInfo&) = default;
};

// The stable port of a device: `phys` without its trailing "/inputN".
std::string port_from_phys(std::string_view phys);

// The port from a udev LIBINPUT_DEVICE_GROUP value ("3/46d/c52b:usb-0000:00:14.0-1"):
// the part after the first ':'; empty when there is none.
std::string port_from_device_group(std::string_view device_group);

}  // namespace odomice
