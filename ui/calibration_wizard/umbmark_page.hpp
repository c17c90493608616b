// SPDX-License-Identifier: GPL-3.0-or-later
// UmbmarkPage: Borenstein's UMBmark check of the calibration just saved.
// Guides clockwise and counter-clockwise squares (the simulator's buttons
// drive umbmark-cw / umbmark-ccw; recordings: one file per run; live: Start
// / Stop), takes each run's measured end offset, and shows the per-run
// errors, the centres of gravity and E_max,syst (core: umbmark.hpp). Every
// added run re-evaluates and keeps the check in the saved file under
// "umbmark". On the simulator the measured end is pre-filled with its true
// end, the page says so, and the user may overwrite it.
#pragma once

#include <QWizardPage>

#include <optional>
#include <vector>

#include "odomice/umbmark.hpp"
#include "calibration_wizard/wizard_context.hpp"

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace odomice::ui {

class SavePage;

class UmbmarkPage : public QWizardPage {
  Q_OBJECT
 public:
  UmbmarkPage(CalibrationContext* context, SavePage* save, QWidget* parent = nullptr);
  void initializePage() override;
  void cleanupPage() override;  // Back during a run abandons it
  const std::optional<UmbmarkResult>& result() const { return result_; }

 private:
  void run(UmbmarkDirection direction);
  void ended(bool ok, const QString& message, const UmbmarkRunEnd& run);
  void addRun();
  void showRuns();

  CalibrationContext* context_;
  SavePage* save_;
  std::optional<Calibration> calibration_;
  QDoubleSpinBox* side_;
  QPushButton* cw_;
  QPushButton* ccw_;
  QPushButton* stop_ = nullptr;
  QLabel* end_;
  QDoubleSpinBox* measured_x_;
  QDoubleSpinBox* measured_y_;
  QPushButton* add_;
  QLabel* truth_note_;  // simulator: the measured end is its true end, overwritable
  QTableWidget* runs_table_;
  QLabel* result_label_;
  std::optional<UmbmarkRunEnd> pending_;
  std::vector<UmbmarkRun> runs_;
  std::optional<UmbmarkResult> result_;
};

}  // namespace odomice::ui
