// SPDX-License-Identifier: GPL-3.0-or-later
// SourceActions: from "the user wants that source" (the toolbar's
// SourceCombo, the File menu) to an open session. Asks what the choice still
// needs (a recording or calibration file dialog, ConnectDialog for a robot's
// address), opens the session (model/source_opening.hpp opens the spec), and
// remembers what was opened (last calibration, last directory, recent
// recordings: AppSettings) and keeps the File menu's recent recordings up to
// date. A cancelled question puts the source combo back on what runs; errors
// go to the status line.
#pragma once

#include <QObject>
#include <QString>

#include "model/source_opening.hpp"

class QMenu;
class QWidget;

namespace odomice::ui {

class AppSettings;
class SourceCombo;
class StatusLine;
class TrackingSession;

class SourceActions : public QObject {
  Q_OBJECT
 public:
  static const QString& calibrationFilter();

  SourceActions(TrackingSession* session, AppSettings* settings, SourceCombo* combo, StatusLine* status,
                QWidget* dialog_parent);

  // Opens `spec`, remembering its files. False (error shown) when it fails.
  bool open(const SourceSpec& spec);
  void pick(SourceKind kind);                       // the source combo, the File menu
  void openRecordingDialog();                       // File → Open recording…
  void chooseCalibration();                         // Calibration… (toolbar, File)
  bool openWithCalibration(const QString& path);    // the current source, tracked with `path`
  QString askCalibration();                         // a file dialog; empty when cancelled
  // The menu listing recent recordings (rebuilt whenever one is opened).
  void setRecentMenu(QMenu* menu);

 private:
  void rebuildRecentMenu();
  void showRunningKind();

  TrackingSession* session_;
  AppSettings* settings_;
  SourceCombo* combo_;
  StatusLine* status_;
  QWidget* dialog_parent_;
  QMenu* recent_menu_ = nullptr;
};

}  // namespace odomice::ui
