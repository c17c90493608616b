// SPDX-License-Identifier: MIT
// fault_report.hpp — what `odomice simulate` says about the faults it made.
//
// The ground truth of simulated_faults() as a CSV for scoring detection
// (`--faults`), and one summary line for stderr. Mice are numbered from 1,
// as in the CLI's messages and the simulated devices' names (sim-1, ...).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/simulator.hpp"

namespace odomice::cli {

// Header `mouse,kind,begin_s,end_s`, then one row per interval: mouse from
// 1, kind as to_string(SimulatedFault), times in seconds on the stream
// clock (that of the recording and of --truth), to the µs. Written atomically.
Status write_faults_csv(const std::string& path, const std::vector<FaultInterval>& faults);

// "mouse 3: 7 lift-offs (1.9 s), over speed 0.8 s; mouse 5: 2 stalls (0.1 s)",
// "" when there is no fault.
std::string fault_summary(const std::vector<FaultInterval>& faults, std::size_t mouse_count);

}  // namespace odomice::cli
