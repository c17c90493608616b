// SPDX-License-Identifier: MIT
#include "odomice/paced_reader.hpp"

namespace odomice {

Status PacedReader::refill() {
  if (next_ < pending_.size()) return {};
  pending_.resize(1024);
  next_ = 0;
  auto n = source_.read(pending_);
  if (!n) {
    pending_.clear();
    return std::move(n).error();
  }
  pending_.resize(*n);
  return {};
}

Result<std::optional<std::int64_t>> PacedReader::peek_time_us() {
  if (auto st = refill(); !st) return std::move(st).error();
  if (next_ >= pending_.size()) return std::optional<std::int64_t>{};
  return std::optional<std::int64_t>{pending_[next_].t_us};
}

Status PacedReader::read_until(std::int64_t until_us, std::vector<Frame>& out) {
  for (;;) {
    if (auto st = refill(); !st) return st;
    if (next_ >= pending_.size()) return {};  // end of stream (or nothing yet, live)
    while (next_ < pending_.size() && pending_[next_].t_us <= until_us) out.push_back(pending_[next_++]);
    if (next_ < pending_.size()) return {};   // the next frame is in the future
  }
}

}  // namespace odomice
