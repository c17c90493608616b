// SPDX-License-Identifier: MIT
// Helpers of the live-mice subcommands (devices, record, live track).
#pragma once

#include <string>

#include "odomice/estimator.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice::cli {

// SIGINT / SIGTERM set a flag instead of killing the process, so a live
// command can close its files cleanly. The loops poll stop_requested() at
// least every read timeout (50 ms).
void install_stop_signals();
bool stop_requested();

// `odomice track` without a recording: tracks the live mice, one CSV row per
// step to `output` (stdout when empty), flushed per row, until SIGINT/SIGTERM.
int run_track_live(const Calibration& calibration, const std::string& params_path,
                   const EstimatorOptions& options, const std::string& output);

}  // namespace odomice::cli
