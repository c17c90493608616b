// SourceChooser: from "the user wants that source" to an open session. Asks
// what the choice still needs (a recording file, a calibration file, a
// robot's address), opens the session, and remembers what was opened (last
// calibration, last directory, recent recordings: AppSettings) and keeps the
// File menu's recent recordings up to date. A cancelled question puts the
// source picker back on what runs; errors go to the status line.
#pragma once

#include <QObject>
#include <QString>

#include "source_factory.hpp"

class QMenu;
class QWidget;

namespace odomice::ui {

class AppSettings;
class SourcePicker;
class StatusLine;
class TrackingSession;

class SourceChooser : public QObject {
  Q_OBJECT
 public:
  static const QString& calibrationFilter();

  SourceChooser(TrackingSession* session, AppSettings* settings, SourcePicker* picker, StatusLine* status,
                QWidget* dialog_parent);

  // Opens `spec`, remembering its files. False (error shown) when it fails.
  bool open(const SourceSpec& spec);
  void pick(SourceKind kind);                       // the picker, the File menu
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
  SourcePicker* picker_;
  StatusLine* status_;
  QWidget* dialog_parent_;
  QMenu* recent_menu_ = nullptr;
};

}  // namespace odomice::ui
