// SPDX-License-Identifier: MIT
#include "odomice/frame_log.hpp"

#include <limits>

namespace odomice {
namespace {

template <class T>
bool fits(std::int64_t v) {
  return v >= std::numeric_limits<T>::min() && v <= std::numeric_limits<T>::max();
}

}  // namespace

void FrameLog::append(const Frame& f) {
  if (size_ >= kMaxFrames) {
    full_ = true;
    return;
  }
  if ((size_ >> kChunkBits) >= chunks_.size()) {
    chunks_.emplace_back().reserve(kChunkFrames);
    chunk_base_us_.push_back(f.t_us);
  }
  auto& packed = chunks_.back();
  ++size_;
  const std::int64_t offset = f.t_us - chunk_base_us_.back();
  if (fits<std::uint32_t>(offset) && fits<std::int16_t>(f.dx) && fits<std::int16_t>(f.dy) && f.device < 255 &&
      std::uint8_t(f.kind) != kEscaped) {
    packed.push_back({std::uint32_t(offset), std::int16_t(f.dx), std::int16_t(f.dy), std::uint8_t(f.device),
                       std::uint8_t(f.kind)});
  } else {
    packed.push_back({std::uint32_t(escaped_.size()), 0, 0, 0, kEscaped});
    escaped_.push_back(f);
  }
}

Frame FrameLog::at(std::size_t i) const {
  const Packed& p = chunks_[i >> kChunkBits][i & (kChunkFrames - 1)];
  if (p.kind == kEscaped) return escaped_[p.t_offset_us];
  Frame f;
  f.t_us = chunk_base_us_[i >> kChunkBits] + std::int64_t(p.t_offset_us);
  f.device = p.device;
  f.kind = FrameKind(p.kind);
  f.dx = p.dx;
  f.dy = p.dy;
  return f;
}

std::size_t FrameLog::bytes() const {
  return chunks_.size() * kChunkFrames * sizeof(Packed) + chunk_base_us_.capacity() * sizeof(std::int64_t) +
         escaped_.capacity() * sizeof(Frame);
}

}  // namespace odomice
