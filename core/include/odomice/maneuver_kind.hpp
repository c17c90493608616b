// SPDX-License-Identifier: MIT
// odomice/maneuver_kind.hpp — the kinds of recorded calibration motion.
//
// Shared by the solver (what a maneuver imposes, docs/design.md#calibration), the step
// machine (one step per kind) and the issues the solver reports (which
// maneuver an issue concerns), so none of them has to include the others.
#pragma once

namespace odomice {

enum class ManeuverKind { forward, lateral, spin, drive };
// The name used in messages and files: "forward push", "lateral push",
// "spin", "free drive" (stable: written as a maneuver's "kind").
const char* to_string(ManeuverKind kind) noexcept;

}  // namespace odomice
