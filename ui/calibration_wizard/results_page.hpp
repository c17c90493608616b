// ResultsPage: solves (CalibrationSteps::solve, joint method) when entered
// and shows the result: per mouse θ (°), position (cm) and resolution
// (counts/cm per axis) each ± 1σ, the residual of every maneuver, the
// solver's warnings, the robot with the mice at their calibrated poses, and
// the per-parameter difference to the previous calibration.
#pragma once

#include <QWizardPage>

class QLabel;
class QListWidget;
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

  CalibrationContext* context_;
  QLabel* error_;
  QLabel* axes_note_;
  QTableWidget* table_;
  QListWidget* residuals_;
  QListWidget* warnings_;
  QTableWidget* differences_;
  QLabel* differences_note_;
  RobotPicture* picture_;
};

}  // namespace odomice::ui
