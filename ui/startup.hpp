// SPDX-License-Identifier: GPL-3.0-or-later
// startup: which source the application opens first (docs/design.md#command-line):
// --replay REC → that recording; --simulate → the simulator; otherwise the
// live mice when any are plugged in and a calibration is known, else the
// simulator, so every view is alive out of the box.
#pragma once

#include <QString>

#include "model/source_opening.hpp"

namespace odomice::ui {

struct StartupArgs {
  bool simulate = false;
  QString replay;           // recording to replay
  QString params;           // calibration given on the command line
  QString last_calibration; // from the settings
};

// With --simulate and a --params file that describes simulated mice (it has
// "simulation" entries), the simulator simulates that file's mice.
SourceSpec startup_spec(const StartupArgs& args, bool mice_present);

// True when the JSON file at `path` has a top-level or per-mouse "simulation" object.
bool describes_simulated_mice(const QString& path);

}  // namespace odomice::ui
