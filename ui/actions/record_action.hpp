// SPDX-License-Identifier: GPL-3.0-or-later
// RecordAction: the checkable "Record" action (toolbar and File menu).
// Checking it asks for a file and starts recording the current session to
// it (libinput-record YAML); unchecking stops. It follows the session: a
// recording stopped elsewhere (a seek back, a write error) unchecks it, and
// the status line shows the recording mark meanwhile.
#pragma once

#include <QAction>

namespace odomice::ui {

class AppSettings;
class StatusLine;
class TrackingSession;

class RecordAction : public QAction {
  Q_OBJECT
 public:
  RecordAction(const QIcon& icon, TrackingSession* session, AppSettings* settings, StatusLine* status,
               QWidget* dialog_parent);

 private:
  void toggle(bool on);
  void showChecked(bool on);  // without acting on it

  TrackingSession* session_;
  AppSettings* settings_;
  StatusLine* status_;
  QWidget* dialog_parent_;
};

}  // namespace odomice::ui
