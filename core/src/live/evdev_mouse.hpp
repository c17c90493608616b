// SPDX-License-Identifier: MIT
// evdev_mouse.hpp — internal: one open evdev mouse and its read loop.
//
// open(): O_RDONLY|O_NONBLOCK, libevdev_new_from_fd, REL_X+REL_Y check,
// EVIOCSCLOCKID(CLOCK_MONOTONIC) (refusal: a warning, carry on), optional
// EVIOCGRAB. drain(): libevdev's canonical loop (tools/libevdev-events.c)
// until EAGAIN, one Frame per SYN_REPORT that carried REL_X/REL_Y.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"

struct libevdev;

namespace odomice::live {

class EvdevMouse {
 public:
  static Result<std::unique_ptr<EvdevMouse>> open(const std::string& node, bool grab);
  ~EvdevMouse();
  EvdevMouse(const EvdevMouse&) = delete;
  EvdevMouse& operator=(const EvdevMouse&) = delete;

  int fd() const { return fd_; }
  const std::string& node() const { return node_; }
  DeviceInfo info() const;  // name, phys, port, ids from the kernel
  bool grabbed() const { return grabbed_; }
  bool clock_monotonic() const { return clock_monotonic_; }

  enum class Drain { ok, gone };
  struct Counts {
    std::uint64_t frames = 0;
    std::uint64_t dropped = 0;
  };
  // Appends this mouse's frames (device = `index`) to `out`. `gone` when the
  // device vanished (ENODEV) or failed for good (logged).
  Drain drain(DeviceIndex index, std::vector<Frame>& out, Counts& counts);

 private:
  EvdevMouse() = default;
  std::string node_;
  int fd_ = -1;
  libevdev* dev_ = nullptr;
  bool grabbed_ = false;
  bool clock_monotonic_ = false;
  // the frame being summed since the last SYN_REPORT
  std::int32_t dx_ = 0;
  std::int32_t dy_ = 0;
  bool has_motion_ = false;
};

}  // namespace odomice::live
