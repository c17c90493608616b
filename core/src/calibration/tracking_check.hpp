// SPDX-License-Identifier: MIT
// tracking_check.hpp — judging a maneuver's tracking evidence (Maneuver::
// gaps, peak_counts_per_s) with each mouse's best known resolution and
// speed limit: which mice lifted off or went too fast, and when.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "odomice/calibration_solver.hpp"

namespace odomice::calib {

struct TrackingFault {
  std::size_t mouse = 0;
  bool over_speed = false;  // false: lifted off
  double at_s = 0.0;        // seconds after the maneuver's first frame
  std::string what;         // "fwd.yaml: mouse 2 (sim-2) sent nothing for 0.30 s from 2.41 s into …"
  std::string remedy;       // "check the mouse's mount height …"
};

// One fault per faulty mouse (its first), in time order.
std::vector<TrackingFault> tracking_faults(const CalibrationInput& in, const Maneuver& m);

}  // namespace odomice::calib
