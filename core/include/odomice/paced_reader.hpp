// SPDX-License-Identifier: MIT
// odomice/paced_reader.hpp — read a Source up to a point in stream time.
//
// For replay at a chosen speed (and for the simulator shown live): the
// caller decides which stream time "now" is, and gets exactly the frames at
// or before it. The first frame beyond is held back for the next call.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"
#include "odomice/source.hpp"

namespace odomice {

class PacedReader {
 public:
  explicit PacedReader(Source& source) : source_(source) {}

  // Time of the next frame not yet returned, or nullopt at the end / on error.
  Result<std::optional<std::int64_t>> peek_time_us();

  // Appends every frame with t_us <= until_us to `out`.
  Status read_until(std::int64_t until_us, std::vector<Frame>& out);

  bool at_end() const { return pending_.empty() && source_.at_end(); }

 private:
  Status refill();

  Source& source_;
  std::vector<Frame> pending_;  // read from the source, not yet returned
  std::size_t next_ = 0;
};

}  // namespace odomice
