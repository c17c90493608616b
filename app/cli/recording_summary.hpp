// SPDX-License-Identifier: MIT
// Per-device statistics of a recording, as `odomice info` prints them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"
#include "odomice/source.hpp"

namespace odomice::cli {

struct DeviceSummary {
  DeviceInfo info;
  std::uint64_t frames = 0;  // motion frames
  std::int64_t sum_rel_x = 0;
  std::int64_t sum_rel_y = 0;
  std::int64_t first_t_us = 0;
  std::int64_t last_t_us = 0;
  std::uint64_t dropped = 0;  // SYN_DROPPED markers

  double duration_s() const { return frames ? (last_t_us - first_t_us) * 1e-6 : 0.0; }
  // Mean report rate while reporting: (frames − 1) / duration.
  double rate_hz() const { return duration_s() > 0 ? (frames - 1) / duration_s() : 0.0; }
};

Result<std::vector<DeviceSummary>> summarize(Source& source);

}  // namespace odomice::cli
