// frame_assembler.hpp — evdev events of one device → odomice Frames.
//
// REL_X / REL_Y are summed between SYN_REPORTs; a SYN_REPORT that closes a
// frame with any REL_X/REL_Y emits a motion Frame stamped with the
// SYN_REPORT's time (frames of buttons / wheel / MSC only are skipped).
// SYN_DROPPED emits a dropped marker and, as the kernel documents, the
// events up to the next SYN_REPORT are discarded. Timestamps are kept
// non-decreasing per device: a frame earlier than the previous one is
// clamped to it (and reported once through backwards()).
#pragma once

#include <cstdint>
#include <optional>

#include "odomice/frame.hpp"

namespace odomice::recording {

struct EvdevEvent {
  std::int64_t sec = 0;
  std::int64_t usec = 0;
  std::uint16_t type = 0;
  std::uint16_t code = 0;
  std::int32_t value = 0;
};

// Limits of a struct input_event as the kernel defines them (EV_MAX 0x1f,
// KEY_MAX 0x2ff is the largest code of any type). kMaxSec keeps sec·1e6 in
// an int64 with room (≈ 31,700 years).
inline constexpr std::int64_t kMaxEventType = 0x1f;
inline constexpr std::int64_t kMaxEventCode = 0x2ff;
inline constexpr std::int64_t kMaxSec = 1'000'000'000'000;

// Why the values of an event are impossible, or nullptr when they are fine.
const char* invalid_event_reason(std::int64_t sec, std::int64_t usec, std::int64_t type,
                                 std::int64_t code, std::int64_t value);

class FrameAssembler {
 public:
  explicit FrameAssembler(DeviceIndex device) : device_(device) {}

  // Feeds one event; returns the Frame it completes, if any.
  std::optional<Frame> push(const EvdevEvent& ev);

  // A marker (device_added / device_removed) at `t_us`, time-clamped.
  Frame marker(FrameKind kind, std::int64_t t_us);

  // At the end of the stream: a dropped marker when a frame was cut off
  // (events after the last SYN_REPORT, or `cut_line`: a truncated last line).
  std::optional<Frame> finish(bool cut_line = false);

  // True once a timestamp went backwards (clamped) / a sum overflowed int32.
  bool backwards() const { return backwards_; }
  bool saturated() const { return saturated_; }

 private:
  Frame make(FrameKind kind, std::int64_t t_us);

  DeviceIndex device_;
  std::int64_t sum_x_ = 0;
  std::int64_t sum_y_ = 0;
  bool has_rel_ = false;
  bool pending_ = false;      // events since the last SYN_REPORT
  bool discarding_ = false;   // after SYN_DROPPED until SYN_REPORT
  std::int64_t last_event_us_ = 0;
  std::int64_t last_frame_us_ = INT64_MIN;
  bool backwards_ = false;
  bool saturated_ = false;
};

}  // namespace odomice::recording
