// SPDX-License-Identifier: GPL-3.0-or-later
#include "actions/record_action.hpp"

#include <QFileDialog>

#include "app_settings.hpp"
#include "tracking_session.hpp"
#include "views/status_line.hpp"

namespace odomice::ui {

RecordAction::RecordAction(const QIcon& icon, TrackingSession* session, AppSettings* settings, StatusLine* status,
                           QWidget* dialog_parent)
    : QAction(icon, tr("Record"), dialog_parent),
      session_(session),
      settings_(settings),
      status_(status),
      dialog_parent_(dialog_parent) {
  setCheckable(true);
  setToolTip(tr("Record the current session to a libinput-record file"));
  connect(this, &QAction::toggled, this, &RecordAction::toggle);
  connect(session, &TrackingSession::recordingChanged, this, [this](bool on) {
    status_->setRecording(on);
    showChecked(on);
  });
}

void RecordAction::showChecked(bool on) {
  const QSignalBlocker block(this);
  setChecked(on);
}

void RecordAction::toggle(bool on) {
  if (!on) {
    (void)session_->stopRecording();
    return;
  }
  const QString path = QFileDialog::getSaveFileName(dialog_parent_, tr("Record to"), settings_->lastDirectory(),
                                                    tr("libinput recording (*.yaml)"));
  if (path.isEmpty() || !session_->startRecording(path)) return showChecked(false);
  status_->showReply(tr("Recording to %1").arg(path), 5000);
}

}  // namespace odomice::ui
