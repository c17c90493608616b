// SPDX-License-Identifier: MIT
#include "odomice/stream_clock.hpp"

#include <time.h>

namespace odomice {

std::int64_t monotonic_now_us() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}

void StreamClock::saw(std::int64_t stamp_us, WallClock::time_point read_at) noexcept {
  if (stamp_us < stamp_us_) return;
  stamp_us_ = stamp_us;
  read_at_ = read_at;
}

std::int64_t StreamClock::now_us(WallClock::time_point wall_now) const noexcept {
  const auto since = std::chrono::duration_cast<std::chrono::microseconds>(wall_now - read_at_);
  return stamp_us_ + since.count() - margin_us_;
}

}  // namespace odomice
