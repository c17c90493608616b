// SPDX-License-Identifier: MIT
// paper_method.hpp — the paper's parameter identification (Section 4).
#pragma once

#include <vector>

#include "odomice/calibration_solver.hpp"

namespace odomice::calib {

// Eq. 6–9 in our conventions (docs/design.md#frames-and-conventions), one resolution per mouse:
//  - Eq. 6: θ_i from the direction of the push's summed counts. The push
//    moved every sensor by (d, 0) in the robot frame, i.e. by R(−θ)(d, 0) in
//    the mouse's (forward, left) frame = (−Σdy, −Σdx)/c, so
//    θ = atan2(0, d) − atan2(−Σdx, −Σdy).
//  - Eq. 7: c_i = |Σ counts| / |d| (the counts projected on the direction of
//    travel, which Eq. 6's θ makes the whole length).
//  - Eq. 8–9: the spin moved sensor i by Ω·J·m_i = Ω(−m_y, m_x), Ω = 2πN;
//    with D_i its summed counts rotated into the robot frame,
//    m_x = D_y / Ω, m_y = −D_x / Ω.
std::vector<MouseModel> paper_solution(const Maneuver& forward, const Maneuver& spin);

}  // namespace odomice::calib
