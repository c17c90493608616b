// SPDX-License-Identifier: MIT
// robot_checks.hpp — the limits of a simulated robot built in code.
//
// The mice file loader checks each key with its own message; robots built
// in code (tests, the GUI's fault menu) skip it, so the simulator checks the
// same limits again before it drives.
#pragma once

#include <optional>

#include "odomice/error.hpp"
#include "odomice/simulator.hpp"

namespace odomice::sim {

// Errc::invalid_argument naming the mouse ("mouse 3: poll_hz ...") and the field.
std::optional<Error> check_robot(const SimulatedRobot& robot);

}  // namespace odomice::sim
