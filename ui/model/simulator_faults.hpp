// SPDX-License-Identifier: GPL-3.0-or-later
// simulator_faults: the failures the GUI's Simulator menu can switch on, each
// applied to one mouse of the simulated robot when the simulator opens.
//
// The same models as a mice file's fault keys (odomice/simulator.hpp), with
// the values of the example files (resources/mice/five-*.json), so what the
// menu shows is what `odomice simulate --mice five-....json` records.
#pragma once

#include <cstddef>

#include "odomice/simulator.hpp"

namespace odomice::ui {

enum class GuiFault { lifting_off, too_slow, wrong_height };

struct SimulatorFaults {
  bool lifting_off = false;   // lifts off at random while driving: 0.5 per s, 0.1–0.5 s each
  bool too_slow = false;      // its sensor tracks only up to 0.7 m/s (and its calibration says so)
  bool wrong_height = false;  // 10× the count noise and 3 % short

  bool on(GuiFault fault) const noexcept;
  void set(GuiFault fault, bool on) noexcept;
  bool any() const noexcept { return lifting_off || too_slow || wrong_height; }
  friend bool operator==(const SimulatorFaults&, const SimulatorFaults&) = default;
};

// The mouse (index) a fault is given to: the 2nd, 3rd and 4th mouse for
// lifting off, too slow and wrong height (the last one on a smaller robot),
// so the three can be told apart when they are on together.
std::size_t faulty_mouse(GuiFault fault, std::size_t mouse_count) noexcept;

// `robot` with the chosen faults applied (each to its faulty_mouse()).
SimulatedRobot with_faults(SimulatedRobot robot, const SimulatorFaults& faults);

}  // namespace odomice::ui
