// SPDX-License-Identifier: GPL-3.0-or-later
// exporters: the run's path as a pose CSV (docs/design.md#pose-csv, written atomically),
// the run as MCAP, and any plot as PNG or PDF (by the file's suffix).
#pragma once

#include <QString>

#include "odomice/error.hpp"

class QCustomPlot;

namespace odomice::ui {

class TrackHistory;
struct SourceSpec;

Status export_path_csv(const TrackHistory& history, const QString& path);
Status export_plot(QCustomPlot& plot, const QString& path);
// The run as MCAP (odomice/run_mcap.hpp: poses, tf, mouse tracks, health,
// raw frames): re-runs `spec` from its start to stream time `until_s` (< 0:
// its end), as `odomice track -o RUN.mcap` does. Live and remote sources
// cannot be re-run: record them, then export the recording.
Status export_run_mcap(const SourceSpec& spec, double until_s, const QString& path);

}  // namespace odomice::ui
