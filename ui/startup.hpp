// startup: which source the application opens first (DESIGN.md §6):
// --replay REC → that recording; --simulate → the simulator; otherwise the
// live mice when any are plugged in and a calibration is known, else the
// simulator, so every view is alive out of the box.
#pragma once

#include <QString>

#include "source_factory.hpp"

namespace odomice::ui {

struct StartupArgs {
  bool simulate = false;
  QString replay;           // recording to replay
  QString params;           // calibration given on the command line
  QString last_calibration; // from the settings
};

SourceSpec startup_spec(const StartupArgs& args, bool mice_present);

}  // namespace odomice::ui
