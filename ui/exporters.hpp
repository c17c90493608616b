// exporters: the run's path as a pose CSV (DESIGN.md §5, written atomically)
// and any plot as PNG or PDF (by the file's suffix).
#pragma once

#include <QString>

#include "odomice/error.hpp"

class QCustomPlot;

namespace odomice::ui {

class TrackHistory;

Status export_path_csv(const TrackHistory& history, const QString& path);
Status export_plot(QCustomPlot& plot, const QString& path);

}  // namespace odomice::ui
