// SPDX-License-Identifier: GPL-3.0-or-later
// ExportActions: the File menu's exports — the path as CSV, the run as MCAP,
// a plot as PNG or PDF. Each asks for a file name, then writes it through
// exporters.hpp; the *To() functions are what happens once the name is
// known (tests call them). The outcome goes to the status line.
#pragma once

#include <QObject>
#include <QString>

class QCustomPlot;
class QWidget;

namespace odomice::ui {

class AppSettings;
class StatusLine;
class TrackingSession;

class ExportActions : public QObject {
  Q_OBJECT
 public:
  ExportActions(const TrackingSession* session, AppSettings* settings, StatusLine* status, QWidget* dialog_parent);

  void exportCsv();
  void exportMcap();
  void exportPlot(QCustomPlot* plot, const QString& what);  // `what`: "path", "residuals", …

  bool exportCsvTo(const QString& path);
  // A finished run is exported whole (as `odomice track -o RUN.mcap`), a
  // running one up to the step shown.
  bool exportMcapTo(const QString& path);
  bool exportPlotTo(QCustomPlot* plot, const QString& path);

 private:
  QString askSaveName(const QString& title, const QString& filter);

  const TrackingSession* session_;
  AppSettings* settings_;
  StatusLine* status_;
  QWidget* dialog_parent_;
};

}  // namespace odomice::ui
