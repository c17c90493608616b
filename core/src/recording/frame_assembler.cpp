#include "frame_assembler.hpp"

#include <algorithm>
#include <limits>

namespace odomice::recording {
namespace {

constexpr std::uint16_t kEvSyn = 0x00;
constexpr std::uint16_t kEvRel = 0x02;
constexpr std::uint16_t kSynReport = 0;
constexpr std::uint16_t kSynDropped = 3;
constexpr std::uint16_t kRelX = 0;
constexpr std::uint16_t kRelY = 1;

}  // namespace

const char* invalid_event_reason(std::int64_t sec, std::int64_t usec, std::int64_t type,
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

Frame FrameAssembler::make(FrameKind kind, std::int64_t t_us) {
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

std::optional<Frame> FrameAssembler::push(const EvdevEvent& ev) {
  const std::int64_t t_us = ev.sec * 1'000'000 + ev.usec;
  last_event_us_ = t_us;
  if (ev.type == kEvSyn && ev.code == kSynDropped) {
    sum_x_ = sum_y_ = 0;
    has_rel_ = false;
    pending_ = false;
    discarding_ = true;
    return make(FrameKind::dropped, t_us);
  }
  if (ev.type == kEvSyn && ev.code == kSynReport) {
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
  if (ev.type == kEvRel && !discarding_) {
    // int64 sums of int32 values cannot overflow within any file we accept
    // (it would take 2^32 events in one frame).
    if (ev.code == kRelX) {
      sum_x_ += ev.value;
      has_rel_ = true;
    } else if (ev.code == kRelY) {
      sum_y_ += ev.value;
      has_rel_ = true;
    }
  }
  return std::nullopt;
}

Frame FrameAssembler::marker(FrameKind kind, std::int64_t t_us) { return make(kind, t_us); }

std::optional<Frame> FrameAssembler::finish(bool cut_line) {
  if (!pending_ && !cut_line) return std::nullopt;
  pending_ = false;
  sum_x_ = sum_y_ = 0;
  has_rel_ = false;
  return make(FrameKind::dropped, last_event_us_);
}

}  // namespace odomice::recording
