// SPDX-License-Identifier: GPL-3.0-or-later
// StepPanel: the wizard's side list of steps with their state (to do / in
// progress / done / needs redo / skipped), the current one in bold, and the
// reason a step needs a redo as its tooltip — the way calibration tools
// show progress. It reads the CalibrationContext; it decides nothing.
#pragma once

#include <QWidget>

#include <vector>

#include "odomice/calibration_steps.hpp"
#include "calibration_wizard/wizard_context.hpp"

class QLabel;

namespace odomice::ui {

class StepPanel : public QWidget {
 public:
  StepPanel(CalibrationContext* context, QWidget* parent = nullptr);
  void setCurrent(int index);  // index into the rows (the wizard's page order)
  void refresh();
  StepState stateOf(CalibrationStep step) const;  // the state shown
  QString noteOf(CalibrationStep step) const;      // its tooltip: why it needs a redo, what it holds

 private:
  struct Row {
    CalibrationStep step;
    QString title;
    QLabel* label;
  };
  CalibrationContext* context_;
  std::vector<Row> rows_;
  int current_ = 0;
};

}  // namespace odomice::ui
