// SPDX-License-Identifier: MIT
// fake_mouse.hpp — fake input devices for umockdev, described as data.
//
// Like libinput's test/litest-device-mouse.c, a test device is a small
// struct; this file turns it into the three texts umockdev needs (see
// ../shared/TESTING-DEVICES.md): the sysfs/udev description
// (umockdev-record format), the evdev ioctl dump libevdev_new_from_fd()
// reads, and evemu event lines. Qt-free, so the benchmark can use it too.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace odomice::test {

enum class FakeKind { mouse, keyboard, touchpad };

struct FakeDevice {
  int event_number = 10;     // /dev/input/eventN
  int input_number = 10;     // parent /sys/.../inputM
  std::string name = "Fake Optical Mouse";
  std::string phys = "usb-0000:00:14.0-1/input0";
  std::uint16_t vendor = 0x046d;
  std::uint16_t product = 0xc077;
  std::optional<std::string> mouse_dpi;  // udev MOUSE_DPI, e.g. "*800@125 1600@125"
  FakeKind kind = FakeKind::mouse;

  std::string node() const { return "/dev/input/event" + std::to_string(event_number); }
  std::string usb_port() const;  // phys without /inputN
};

// A mouse on USB port usb-0000:00:14.0-PORT (/dev/input/eventN, parent
// input(N+100)), named after its port.
FakeDevice mouse_on_port(int event_number, int port);

// umockdev-record text: the eventN node and its inputM parent.
std::string umockdev_description(const FakeDevice& device);

// umockdev ioctl dump for libevdev 1.13's libevdev_new_from_fd().
std::string ioctl_dump(const FakeDevice& device);

// One evemu line: "E: SEC.USEC TYPE CODE VALUE". Beware: umockdev 0.17
// reads USEC with a leading zero as octal (".004000" → 2048 µs); files for
// umockdev-run keep their microseconds >= 100000 where timing matters.
std::string evemu_line(std::int64_t t_us, int type, int code, int value);

// A motion report (REL_X, REL_Y, SYN_REPORT) as evemu lines; zero axes are
// left out as the kernel does.
std::string evemu_motion(std::int64_t t_us, int dx, int dy);

}  // namespace odomice::test
