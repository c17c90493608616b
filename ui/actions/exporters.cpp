// SPDX-License-Identifier: GPL-3.0-or-later
#include "actions/exporters.hpp"

#include <QFileInfo>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <qcustomplot.h>

#include "odomice/atomic_file.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/run_mcap.hpp"
#include "model/source_opening.hpp"
#include "model/track_history.hpp"

namespace odomice::ui {

Status export_path_csv(const TrackHistory& history, const QString& path) {
  // Build in memory, then write atomically: a failed export never leaves a
  // half-written CSV where a previous good one was.
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* mem = open_memstream(&buffer, &size);
  if (!mem) return Error{Errc::io_error, path.toStdString() + ": out of memory"};
  const bool ok = history.write_csv(mem);
  std::fclose(mem);
  std::string contents(buffer, size);
  std::free(buffer);
  if (!ok) return Error{Errc::io_error, path.toStdString() + ": cannot format the CSV"};
  return write_file_atomically(path.toStdString(), contents);
}

Status export_plot(QCustomPlot& plot, const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  bool ok = false;
  if (suffix == QStringLiteral("pdf"))
    ok = plot.savePdf(path);
  else if (suffix == QStringLiteral("png"))
    ok = plot.savePng(path, 0, 0, 2.0);
  else
    return Error{Errc::invalid_argument, path.toStdString() + ": choose a .png or .pdf file name"};
  if (!ok) return Error{Errc::io_error, path.toStdString() + ": cannot write the plot"};
  return {};
}

Status export_run_mcap(const SourceSpec& spec, double until_s, const QString& path) {
  if (spec.kind == SourceKind::live || spec.kind == SourceKind::remote)
    return Error{Errc::unsupported, std::string("MCAP export re-runs the source: record the ") +
                                        to_string(spec.kind) + " first, then export the recording"};
  auto opened = open_source(spec);
  if (!opened) return std::move(opened).error();
  return odomice::export_run_mcap(path.toStdString(), *opened->source, opened->mice,
                                  opened->device_to_mouse, spec.estimator, {}, until_s);
}

}  // namespace odomice::ui
