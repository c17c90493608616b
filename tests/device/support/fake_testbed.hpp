// SPDX-License-Identifier: MIT
// fake_testbed.hpp — a umockdev test bed holding fake mice (RAII).
//
// The process must run under `umockdev-wrapper` (the CTest command does
// that): the preload redirects /sys and /dev to the bed. Devices are added
// and removed at run time, with the uevents a libudev monitor sees; their
// node is a pty whose master side the test writes raw input_events into.
//
// Keep the backlog small: the pty's line discipline buffers 4 KiB, and when
// it fills, a read can end mid-event (libevdev then fails with EINVAL, which
// a kernel evdev node never does). Tests write a few dozen frames, then wait
// for the reader, as a real mouse at 1 kHz never gets ahead of it.
#pragma once

#include <linux/input.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fake_mouse.hpp"

typedef struct _UMockdevTestbed UMockdevTestbed;

namespace odomice::test {

class FakeTestbed {
 public:
  FakeTestbed();
  ~FakeTestbed();
  FakeTestbed(const FakeTestbed&) = delete;
  FakeTestbed& operator=(const FakeTestbed&) = delete;

  // Adds the device (sysfs + node + ioctls); sends an "add" uevent when
  // `announce` (what a hotplug looks like). Returns false with error().
  bool add(const FakeDevice& device, bool announce = false);
  // "remove" uevent, then the node and its parent leave the bed.
  void remove(const FakeDevice& device);

  // Raw events into the node (what the kernel would queue for readers).
  bool write_event(const FakeDevice& device, std::int64_t t_us, int type, int code, int value);
  bool write_motion(const FakeDevice& device, std::int64_t t_us, int dx, int dy);
  bool write_dropped(const FakeDevice& device, std::int64_t t_us);
  bool write_events(const FakeDevice& device, const input_event* events, std::size_t n);

  // The real path of the device node inside the bed (for chmod).
  std::string node_path(const FakeDevice& device) const;
  std::string root_dir() const;
  const std::string& error() const { return error_; }

 private:
  UMockdevTestbed* bed_ = nullptr;
  std::string scratch_;  // temp dir for ioctl dumps
  std::string error_;
};

// CLOCK_MONOTONIC now, in µs (the clock live frames are stamped on).
std::int64_t monotonic_now_us();

}  // namespace odomice::test
