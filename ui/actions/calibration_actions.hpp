// SPDX-License-Identifier: GPL-3.0-or-later
// CalibrationActions: the Calibration menu — the wizard (issue 6) on the
// current source kind, compared with (and by default replacing) the
// calibration tracked with now; the Surface switcher (the checked surface
// is the one tracked with); and File → "Hide calibrated mice from the
// desktop…", which shows the udev rule for the calibration's mice. On save
// the window tracks with the new file.
#pragma once

#include <QObject>

class QMenuBar;
class QWidget;

namespace odomice::ui {

class AppSettings;
class CalibrationWizard;
class SourceActions;
class StatusLine;
class SurfaceMenu;
class TrackingSession;

class CalibrationActions : public QObject {
  Q_OBJECT
 public:
  CalibrationActions(TrackingSession* session, AppSettings* settings, SourceActions* sources, StatusLine* status,
                     QWidget* dialog_parent);

  void addMenu(QMenuBar* bar);
  CalibrationWizard* openWizard();
  void showUdevRule();

 private:
  TrackingSession* session_;
  AppSettings* settings_;
  SourceActions* sources_;
  StatusLine* status_;
  QWidget* dialog_parent_;
  SurfaceMenu* surface_menu_ = nullptr;
};

}  // namespace odomice::ui
