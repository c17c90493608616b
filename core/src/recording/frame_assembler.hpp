// SPDX-License-Identifier: MIT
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

#include <algorithm>
#include <cstdint>
#include <limits>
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
inline const char* invalid_event_reason(std::int64_t sec, std::int64_t usec, std::int64_t type,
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

// ---- inline: called once per event line of a recording ----------------------
// (Inlined into the readers' loops: they cost ~60 instructions per event as
// calls into another file, callgrind; see parse_event_numbers_fast.)

namespace frame_codes {

constexpr std::uint16_t kEvSyn = 0x00;
constexpr std::uint16_t kEvRel = 0x02;
constexpr std::uint16_t kSynReport = 0;
constexpr std::uint16_t kSynDropped = 3;
constexpr std::uint16_t kRelX = 0;
constexpr std::uint16_t kRelY = 1;

}  // namespace frame_codes

inline const char* invalid_event_reason(std::int64_t sec, std::int64_t usec, std::int64_t type,
                                        std::int64_t code, std::int64_t value) {
  if (sec < 0) return "event seconds are negative";
  if (sec > kMaxSec) return "event seconds out of range";
  if (usec < 0 || usec >= 1'000'000) return "event microseconds not in [0, 999999]";
  if (type < 0 || type > kMaxEventType) return "event type out of range (0..0x1f)";
  if (code < 0 || code > kMaxEventCode) return "event code out of range (0..0x2ff)";
  if (value < std::numeric_limits<std::int32_t>::min() || value > std::numeric_limits<std::int32_t>::max())
    return "event value does not fit in 32 bits";
  return nullptr;
}

inline Frame FrameAssembler::make(FrameKind kind, std::int64_t t_us) {
  if (t_us < last_frame_us_) {
    t_us = last_frame_us_;
    backwards_ = true;
  }
  last_frame_us_ = t_us;
  Frame f;
  f.t_us = t_us;
  f.device = device_;
  f.kind = kind;
  return f;
}

inline std::optional<Frame> FrameAssembler::push(const EvdevEvent& ev) {
  const std::int64_t t_us = ev.sec * 1'000'000 + ev.usec;
  last_event_us_ = t_us;
  if (ev.type == frame_codes::kEvSyn && ev.code == frame_codes::kSynDropped) {
    sum_x_ = sum_y_ = 0;
    has_rel_ = false;
    pending_ = false;
    discarding_ = true;
    return make(FrameKind::dropped, t_us);
  }
  if (ev.type == frame_codes::kEvSyn && ev.code == frame_codes::kSynReport) {
    const bool emit = has_rel_ && !discarding_;
    std::optional<Frame> out;
    if (emit) {
      Frame f = make(FrameKind::motion, t_us);
      constexpr std::int64_t lo = std::numeric_limits<std::int32_t>::min();
      constexpr std::int64_t hi = std::numeric_limits<std::int32_t>::max();
      if (sum_x_ < lo || sum_x_ > hi || sum_y_ < lo || sum_y_ > hi) saturated_ = true;
      f.dx = static_cast<std::int32_t>(std::clamp(sum_x_, lo, hi));
      f.dy = static_cast<std::int32_t>(std::clamp(sum_y_, lo, hi));
      out = f;
    }
    sum_x_ = sum_y_ = 0;
    has_rel_ = false;
    pending_ = false;
    discarding_ = false;
    return out;
  }
  pending_ = true;
  if (ev.type == frame_codes::kEvRel && !discarding_) {
    // int64 sums of int32 values cannot overflow within any file we accept
    // (it would take 2^32 events in one frame).
    if (ev.code == frame_codes::kRelX) {
      sum_x_ += ev.value;
      has_rel_ = true;
    } else if (ev.code == frame_codes::kRelY) {
      sum_y_ += ev.value;
      has_rel_ = true;
    }
  }
  return std::nullopt;
}

}  // namespace odomice::recording
