// SPDX-License-Identifier: GPL-3.0-or-later
#include "actions/source_actions.hpp"

#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>

#include "app_settings.hpp"
#include "dialogs/connect_dialog.hpp"
#include "tracking_session.hpp"
#include "views/source_combo.hpp"
#include "views/status_line.hpp"

namespace odomice::ui {
namespace {

const QString& recording_filter() {
  static const QString filter = QObject::tr("Recordings (*.yaml *.yml *.evemu *.events);;All files (*)");
  return filter;
}

}  // namespace

const QString& SourceActions::calibrationFilter() {
  static const QString filter = QObject::tr("Calibration (*.json);;All files (*)");
  return filter;
}

SourceActions::SourceActions(TrackingSession* session, AppSettings* settings, SourceCombo* combo,
                             StatusLine* status, QWidget* dialog_parent)
    : QObject(dialog_parent),
      session_(session),
      settings_(settings),
      combo_(combo),
      status_(status),
      dialog_parent_(dialog_parent) {
  connect(combo, &SourceCombo::picked, this, &SourceActions::pick);
}

void SourceActions::setRecentMenu(QMenu* menu) {
  recent_menu_ = menu;
  rebuildRecentMenu();
}

void SourceActions::rebuildRecentMenu() {
  if (!recent_menu_) return;
  recent_menu_->clear();
  const QStringList recent = settings_->recentRecordings();
  for (const QString& path : recent) {
    recent_menu_->addAction(path, this, [this, path] {
      SourceSpec spec = session_->spec();
      spec.kind = SourceKind::recording;
      spec.recording_path = path.toStdString();
      if (spec.calibration_path.empty()) spec.calibration_path = settings_->lastCalibration().toStdString();
      open(spec);
    });
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

void SourceActions::showRunningKind() { combo_->setCurrentKind(session_->spec().kind); }

bool SourceActions::open(const SourceSpec& spec) {
  if (!session_->open(spec)) {
    combo_->setCurrentKind(session_->isOpen() ? session_->spec().kind : spec.kind);
    return false;
  }
  if (!spec.calibration_path.empty()) settings_->setLastCalibration(QString::fromStdString(spec.calibration_path));
  if (spec.kind == SourceKind::recording) {
    settings_->addRecentRecording(QString::fromStdString(spec.recording_path));
    rebuildRecentMenu();
  }
  return true;
}

QString SourceActions::askCalibration() {
  return QFileDialog::getOpenFileName(dialog_parent_, tr("Calibration file"), settings_->lastDirectory(),
                                      calibrationFilter());
}

void SourceActions::pick(SourceKind kind) {
  SourceSpec spec = session_->spec();
  spec.kind = kind;
  if (kind == SourceKind::simulator) {
    spec.calibration_path.clear();
    open(spec);
    return;
  }
  if (kind == SourceKind::recording) return openRecordingDialog();
  if (kind == SourceKind::remote) {
    const auto address = ConnectDialog::ask(dialog_parent_, QString::fromStdString(spec.remote_address));
    if (!address) return showRunningKind();
    spec.remote_address = address->toStdString();
  }
  if (spec.calibration_path.empty()) spec.calibration_path = settings_->lastCalibration().toStdString();
  if (spec.calibration_path.empty()) spec.calibration_path = askCalibration().toStdString();
  if (spec.calibration_path.empty()) {
    status_->showError(tr("Live mice need a calibration file: run the calibration, or choose one with Calibration…"));
    return showRunningKind();
  }
  open(spec);
}

void SourceActions::openRecordingDialog() {
  const QString path = QFileDialog::getOpenFileName(dialog_parent_, tr("Open recording"), settings_->lastDirectory(),
                                                    recording_filter());
  if (path.isEmpty()) return showRunningKind();
  settings_->setLastDirectory(QFileInfo(path).absolutePath());
  SourceSpec spec = session_->spec();
  spec.kind = SourceKind::recording;
  spec.recording_path = path.toStdString();
  if (spec.calibration_path.empty()) spec.calibration_path = settings_->lastCalibration().toStdString();
  if (spec.calibration_path.empty()) spec.calibration_path = askCalibration().toStdString();
  open(spec);
}

void SourceActions::chooseCalibration() {
  const QString path = askCalibration();
  if (!path.isEmpty()) openWithCalibration(path);
}

bool SourceActions::openWithCalibration(const QString& path) {
  SourceSpec spec = session_->spec();
  spec.calibration_path = path.toStdString();
  return open(spec);
}

}  // namespace odomice::ui
