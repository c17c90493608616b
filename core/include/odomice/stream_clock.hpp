// SPDX-License-Identifier: MIT
// odomice/stream_clock.hpp — "now" on a live stream's clock, from the wall clock.
//
// A live estimator must close steps while the mice are still (a mouse that
// does not move sends nothing), so it needs the stream's current time
// without a frame. The stream's clock is the frames' stamps: the kernel's
// CLOCK_MONOTONIC, or the clock of a device that refused EVIOCSCLOCKID, or a
// replayed file's — not necessarily this machine's. So "now" is the newest
// stamp seen plus the steady-clock time since that frame was read: a lower
// bound of the true stream time (a frame is stamped before it is read), so
// a step closed on it is due. `margin_us` holds "now" that much further back
// for frames a loaded system delivers late.
//
// Not thread-safe: one reader thread feeds and asks it.
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>

namespace odomice {

// CLOCK_MONOTONIC in µs: the clock the live reader asks evdev to stamp with
// (EVIOCSCLOCKID) and stamps its own markers (device added / removed) on.
std::int64_t monotonic_now_us() noexcept;

class StreamClock {
 public:
  using WallClock = std::chrono::steady_clock;

  explicit StreamClock(std::int64_t margin_us = 0) noexcept : margin_us_(margin_us) {}

  // A frame stamped `stamp_us` was just read (at `read_at`). Older stamps
  // than the newest seen are ignored: the clock never goes back.
  void saw(std::int64_t stamp_us) { saw(stamp_us, WallClock::now()); }
  void saw(std::int64_t stamp_us, WallClock::time_point read_at) noexcept;

  // False until the first frame: there is no stream time to extrapolate.
  bool known() const noexcept { return stamp_us_ != kNone; }

  // Newest stamp + wall time since it was read − margin_us (only when known()).
  std::int64_t now_us() const { return now_us(WallClock::now()); }
  std::int64_t now_us(WallClock::time_point wall_now) const noexcept;

 private:
  static constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::min();
  std::int64_t margin_us_;
  std::int64_t stamp_us_ = kNone;
  WallClock::time_point read_at_;
};

}  // namespace odomice
