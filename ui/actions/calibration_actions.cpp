// SPDX-License-Identifier: GPL-3.0-or-later
#include "actions/calibration_actions.hpp"

#include <QFileInfo>
#include <QMenuBar>

#include "odomice/calibration_file.hpp"
#include "odomice/udev_rule.hpp"

#include "actions/source_actions.hpp"
#include "app_settings.hpp"
#include "calibration_wizard/calibration_wizard.hpp"
#include "calibration_wizard/surface_menu.hpp"
#include "dialogs/udev_rule_dialog.hpp"
#include "tracking_session.hpp"
#include "views/status_line.hpp"

namespace odomice::ui {

CalibrationActions::CalibrationActions(TrackingSession* session, AppSettings* settings, SourceActions* sources,
                                       StatusLine* status, QWidget* dialog_parent)
    : QObject(dialog_parent),
      session_(session),
      settings_(settings),
      sources_(sources),
      status_(status),
      dialog_parent_(dialog_parent) {}

void CalibrationActions::addMenu(QMenuBar* bar) {
  QMenu* menu = bar->addMenu(tr("Cali&bration"));
  menu->addAction(tr("Calibrate…"), this, [this] { openWizard(); })->setObjectName(QStringLiteral("action_calibrate"));
  surface_menu_ = new SurfaceMenu(tr("Surface"), menu);
  menu->addMenu(surface_menu_);
  connect(surface_menu_, &SurfaceMenu::chosen, this, [this](const QString& path) { sources_->openWithCalibration(path); });
  // The surface tracked with now is the checked one.
  connect(session_, &TrackingSession::sourceChanged, surface_menu_,
          [this] { surface_menu_->setCurrentPath(QString::fromStdString(session_->spec().calibration_path)); });
}

CalibrationWizard* CalibrationActions::openWizard() {
  const SourceSpec& spec = session_->spec();
  CalibrationOptions options;
  options.origin = spec.kind == SourceKind::live        ? WizardOrigin::live
                   : spec.kind == SourceKind::recording ? WizardOrigin::recordings
                                                        : WizardOrigin::simulator;
  if (!spec.simulator_mice_path.empty())
    if (auto robot = load_simulated_robot(spec.simulator_mice_path)) options.robot = std::move(*robot);
  // The current calibration is the one to compare with, and the file a re-check replaces.
  const std::string previous = spec.calibration_path.empty() && spec.kind != SourceKind::simulator
                                   ? settings_->lastCalibration().toStdString()
                                   : spec.calibration_path;
  if (!previous.empty()) {
    if (auto cal = load_calibration(previous)) {
      options.previous = std::move(*cal);
      options.previous_path = previous;
      options.save_path = previous;
    }
  }
  auto* wizard = new CalibrationWizard(std::move(options), dialog_parent_);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  connect(wizard, &CalibrationWizard::saved, this, [this](const QString& path, const QString& surface) {
    if (sources_->openWithCalibration(path)) status_->showNews(tr("Calibration for %1 saved to %2").arg(surface, path), 15000);
    if (surface_menu_) surface_menu_->setCurrentPath(path);
  });
  wizard->open();
  return wizard;
}

// The calibration being tracked with (else the last one, else ask): its
// mice's ports are what the rule hides.
void CalibrationActions::showUdevRule() {
  QString path = QString::fromStdString(session_->spec().calibration_path);
  if (path.isEmpty()) path = settings_->lastCalibration();
  if (path.isEmpty()) path = sources_->askCalibration();
  if (path.isEmpty()) return;
  auto calibration = load_calibration(path.toStdString());
  if (!calibration) return status_->showError(QString::fromStdString(calibration.error().message));
  auto rule = udev_hide_rule(*calibration, path.toStdString());
  if (!rule) return status_->showError(QString::fromStdString(rule.error().message));
  auto* dialog = new UdevRuleDialog(QString::fromStdString(*rule), QFileInfo(path).fileName(), dialog_parent_);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->open();
}

}  // namespace odomice::ui
