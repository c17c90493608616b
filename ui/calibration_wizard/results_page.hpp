// SPDX-License-Identifier: GPL-3.0-or-later
// ResultsPage: solves (CalibrationSteps::solve, joint method) when entered
// and shows the result: per mouse θ (°), position (cm) and resolution
// (counts/cm per axis) each ± 1σ, the residual of every maneuver, the
// solver's warnings, the robot with the mice at their calibrated poses, and
// the per-parameter difference to the previous calibration. When the solve
// fails it says so, names the maneuver to redo (with a button that goes
// back to it) and the side panel marks Results and that maneuver "needs
// redo" with the solver's error; which maneuver, and whether retyping its
// value is enough, come from the error's code (adviceFor), not its text.
#pragma once

#include <QWizardPage>

#include <optional>

#include "odomice/calibration_steps.hpp"

class QLabel;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace odomice::ui {

class CalibrationContext;
class RobotPicture;

class ResultsPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit ResultsPage(CalibrationContext* context, QWidget* parent = nullptr);
  void initializePage() override;
  bool isComplete() const override;

 private:
  void showResult();
  void showSolveError(const QString& message, const std::optional<CalibrationIssue>& issue);  // and what to redo

  CalibrationContext* context_;
  QLabel* error_;
  QPushButton* redo_;  // "Go back to the forward push": the maneuver a failed solve names
  std::optional<CalibrationStep> redo_step_;
  QLabel* axes_note_;
  QTableWidget* table_;
  QListWidget* residuals_;
  QListWidget* warnings_;
  QTableWidget* differences_;
  QLabel* differences_note_;
  QWidget* differences_box_;
  RobotPicture* picture_;
};

}  // namespace odomice::ui
