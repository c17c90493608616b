// SPDX-License-Identifier: GPL-3.0-or-later
#include "startup.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace odomice::ui {

bool describes_simulated_mice(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return false;  // open_source reports the error
  const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
  if (root.contains(QStringLiteral("simulation"))) return true;
  const QJsonArray mice = root.value(QStringLiteral("mice")).toArray();
  for (const auto& mouse : mice)
    if (mouse.toObject().contains(QStringLiteral("simulation"))) return true;
  return false;
}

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
    // A mice file with "simulation" entries (faults, poll rates: e.g.
    // resources/mice/four-one-faulty.json) is what to simulate, tracked with
    // its nominal mice — a healthy calibration meeting a faulty mouse.
    spec.calibration_path = args.params.toStdString();
    if (!args.params.isEmpty() && describes_simulated_mice(args.params))
      spec.simulator_mice_path = args.params.toStdString();
  }
  return spec;
}

}  // namespace odomice::ui
