// SPDX-License-Identifier: MIT
// odomice/live_source.hpp — live USB mice through evdev (libevdev), as a Source.
//
// One reader thread poll()s every mouse, a udev monitor (hotplug) and a stop
// eventfd. Per mouse it runs libevdev's canonical read loop
// (tools/libevdev-events.c): events are summed into one Frame per
// SYN_REPORT, stamped with the kernel timestamp; LIBEVDEV_READ_STATUS_SYNC
// (the kernel's SYN_DROPPED) is handled, not aborted: the partial frame is
// discarded, libevdev resyncs, a FrameKind::dropped marker enters the stream
// and the mouse's `dropped` counter goes up.
//
// Clock: EVIOCSCLOCKID(CLOCK_MONOTONIC) right after open; a device that
// refuses keeps its default clock and we carry on with a warning (umockdev
// refuses with ENOENT). Markers (added / removed) are stamped with
// CLOCK_MONOTONIC when noticed. Each poll round is sorted by time; frames of
// one mouse leave in time order with their kernel stamps untouched. A frame
// older than one of another mouse already delivered (it was read a round
// later) keeps its stamp — the estimator places it while its step is open —
// and is counted in `late_frames()`.
//
// Hotplug: unplug (ENODEV on read, POLLHUP/POLLERR, or a udev "remove") gives
// a device_removed marker; the other mice go on. A mouse that appears (udev
// "add") on the USB port of a removed one rebinds to the same DeviceIndex
// (DeviceInfo::node is updated) after a device_added marker; mice on new
// ports are ignored unless LiveOptions::append_new_mice. A new node that
// cannot be opened yet is retried for a short while.
//
// Frames cross to the consumer through a bounded lock-protected queue
// (default 2^16 frames: 8 s of 8 mice at 1 kHz). When it is full new frames
// are counted in overflowed_frames() and lost. read() blocks up to
// `read_timeout`, then returns 0 frames with at_end() false. After stop(),
// read() drains the queue and at_end() becomes true.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"
#include "odomice/source.hpp"

namespace odomice {

struct LiveOptions {
  bool grab = false;  // EVIOCGRAB each mouse (also after a rebind): no desktop cursor motion
  std::chrono::milliseconds read_timeout{50};
  std::size_t queue_frames = std::size_t{1} << 16;
  bool watch_hotplug = true;     // udev monitor for remove / add
  bool append_new_mice = false;  // mice on unknown ports become new devices
};

// What the reader knows about one mouse (thread-safe snapshot).
struct LiveDeviceState {
  bool present = false;          // open now (false after unplug, until rebound)
  bool grab_requested = false;   // EVIOCGRAB was issued and succeeded for the open node
  bool clock_monotonic = false;  // EVIOCSCLOCKID(CLOCK_MONOTONIC) was accepted
  std::uint64_t frames = 0;      // motion frames delivered
  std::uint64_t dropped = 0;     // SYN_DROPPED seen
  std::uint64_t removals = 0;
  std::uint64_t rebinds = 0;
};

class LiveSource final : public Source {
 public:
  // Opens `nodes` (e.g. "/dev/input/event5"), or with an empty list every
  // mouse discover_mice() finds (not_found when there is none). Any node that
  // fails gives its error (permission_denied names the input group and the
  // udev rule; busy when --grab meets another grab; invalid_argument when the
  // node has no REL_X / REL_Y).
  static Result<std::unique_ptr<LiveSource>> open(const std::vector<std::string>& nodes,
                                                  LiveOptions options = {});
  ~LiveSource() override;

  std::vector<DeviceInfo> devices() const override;
  Result<std::size_t> read(std::span<Frame> out) override;
  bool at_end() const override;
  std::string description() const override;

  LiveDeviceState state(DeviceIndex device) const;
  std::uint64_t overflowed_frames() const;
  std::uint64_t late_frames() const;

  // Ends the reader thread (idempotent, thread-safe).
  void stop();

  struct Impl;

 private:
  explicit LiveSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace odomice
