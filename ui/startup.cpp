#include "startup.hpp"

namespace odomice::ui {

SourceSpec startup_spec(const StartupArgs& args, bool mice_present) {
  SourceSpec spec;
  const QString calibration = args.params.isEmpty() ? args.last_calibration : args.params;
  if (!args.simulate && !args.replay.isEmpty()) {
    spec.kind = SourceKind::recording;
    spec.recording_path = args.replay.toStdString();
    spec.calibration_path = calibration.toStdString();
  } else if (!args.simulate && mice_present && !calibration.isEmpty()) {
    spec.kind = SourceKind::live;
    spec.calibration_path = calibration.toStdString();
  } else {
    spec.kind = SourceKind::simulator;
    // The simulator tracks with its own true mice unless a calibration was
    // asked for explicitly (to try that calibration against the simulator).
    spec.calibration_path = args.params.toStdString();
  }
  return spec;
}

}  // namespace odomice::ui
