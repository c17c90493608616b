// SPDX-License-Identifier: GPL-3.0-or-later
#include "actions/export_actions.hpp"

#include <QApplication>
#include <QFileDialog>

#include <qcustomplot.h>

#include "actions/exporters.hpp"
#include "app_settings.hpp"
#include "tracking_session.hpp"
#include "views/status_line.hpp"

namespace odomice::ui {

ExportActions::ExportActions(const TrackingSession* session, AppSettings* settings, StatusLine* status,
                             QWidget* dialog_parent)
    : QObject(dialog_parent), session_(session), settings_(settings), status_(status), dialog_parent_(dialog_parent) {}

QString ExportActions::askSaveName(const QString& title, const QString& filter) {
  return QFileDialog::getSaveFileName(dialog_parent_, title, settings_->lastDirectory(), filter);
}

void ExportActions::exportCsv() {
  const QString path = askSaveName(tr("Export path CSV"), tr("CSV (*.csv)"));
  if (!path.isEmpty()) exportCsvTo(path);
}

bool ExportActions::exportCsvTo(const QString& path) {
  if (auto st = export_path_csv(session_->history(), path); !st) {
    status_->showError(QString::fromStdString(st.error().message));
    return false;
  }
  status_->showReply(tr("Path written to %1").arg(path), 5000);
  return true;
}

void ExportActions::exportMcap() {
  const QString path = askSaveName(tr("Export run as MCAP"), tr("MCAP (*.mcap)"));
  if (!path.isEmpty()) exportMcapTo(path);
}

bool ExportActions::exportMcapTo(const QString& path) {
  const auto& t_s = session_->history().t_s();
  const double until_s = session_->isFinished() || t_s.empty() ? -1.0 : t_s.back();
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const Status st = export_run_mcap(session_->spec(), until_s, path);
  QApplication::restoreOverrideCursor();
  if (!st) {
    status_->showError(QString::fromStdString(st.error().message));
    return false;
  }
  status_->showReply(tr("Run written to %1").arg(path), 5000);
  return true;
}

void ExportActions::exportPlot(QCustomPlot* plot, const QString& what) {
  const QString path = askSaveName(tr("Export %1 plot").arg(what), tr("PNG image (*.png);;PDF (*.pdf)"));
  if (!path.isEmpty()) exportPlotTo(plot, path);
}

bool ExportActions::exportPlotTo(QCustomPlot* plot, const QString& path) {
  if (auto st = export_plot(*plot, path); !st) {
    status_->showError(QString::fromStdString(st.error().message));
    return false;
  }
  status_->showReply(tr("Plot written to %1").arg(path), 5000);
  return true;
}

}  // namespace odomice::ui
