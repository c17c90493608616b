// SPDX-License-Identifier: MIT
#include "frame_assembler.hpp"

namespace odomice::recording {

Frame FrameAssembler::marker(FrameKind kind, std::int64_t t_us) { return make(kind, t_us); }

std::optional<Frame> FrameAssembler::finish(bool cut_line) {
  if (!pending_ && !cut_line) return std::nullopt;
  pending_ = false;
  sum_x_ = sum_y_ = 0;
  has_rel_ = false;
  return make(FrameKind::dropped, last_event_us_);
}

}  // namespace odomice::recording
