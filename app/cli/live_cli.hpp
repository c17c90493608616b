// Helpers of the live-mice subcommands (devices, record, live track).
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>
#include <string>

#include "odomice/estimator.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice::cli {

// SIGINT / SIGTERM set a flag instead of killing the process, so a live
// command can close its files cleanly. The loops poll stop_requested() at
// least every read timeout (50 ms).
void install_stop_signals();
bool stop_requested();

// The live stream's clock ("now" on the frames' stamps) from the wall
// clock: the newest frame's stamp plus the steady-clock time since it was
// read. A lower bound of the true stream time, so steps it closes are due.
class StreamClock {
 public:
  void saw(std::int64_t stamp_us);  // a frame with this stamp was just read
  bool known() const noexcept { return stamp_us_ != kNone; }
  std::int64_t now_us() const;

 private:
  static constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::min();
  std::int64_t stamp_us_ = kNone;
  std::chrono::steady_clock::time_point read_at_;
};

// `odomice track` without a recording: tracks the live mice, one CSV row per
// step to `output` (stdout when empty), flushed per row, until SIGINT/SIGTERM.
int run_track_live(const Calibration& calibration, const std::string& params_path,
                   const EstimatorOptions& options, const std::string& output);

}  // namespace odomice::cli
