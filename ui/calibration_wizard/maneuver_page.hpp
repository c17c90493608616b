// SPDX-License-Identifier: GPL-3.0-or-later
// ManeuverPage: what the forward push, spin, lateral push and free drive
// pages share — the measured value, the controls that record the maneuver
// from the wizard's origin (a "Simulate" button, a recording chooser, or
// Start/Stop for live mice), Redo, the step's state, and the live panel
// (distance bar from raw counts, straightness, spin angle — or why it
// cannot be known yet, each mouse's path and the radii the turns imply —,
// silent-mouse warning) read from CalibrationSteps::live(). Subclasses only describe
// their step (ManeuverSpec) and may add a picture.
#pragma once

#include <QString>
#include <QTimer>
#include <QWizardPage>

#include <optional>

#include "odomice/calibration_steps.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QVBoxLayout;

namespace odomice::ui {

class CalibrationContext;

struct ManeuverSpec {
  CalibrationStep step = CalibrationStep::forward;
  QString title, instructions;
  QString value_label;      // empty: no measured value (free drive)
  double value_default = 0.55, value_min = -10.0, value_max = 10.0;
  int decimals = 3;
  QString value_suffix = QStringLiteral(" m");
  bool has_direction = false;  // spin: CCW / CW
  bool optional = false;
  QString skip_note;           // shown on optional pages: what skipping means
  QString simulate_text;       // "Simulate the push"
  // The simulator only: drive duration (s); 0 = not shown.
  double simulated_duration_s = 0.0;
};

class ManeuverPage : public QWizardPage {
  Q_OBJECT
 public:
  ManeuverPage(CalibrationContext* context, ManeuverSpec spec, QWidget* parent = nullptr);

  bool isComplete() const override;
  bool validatePage() override;
  void initializePage() override;
  void cleanupPage() override;  // Back while recording abandons the recording

  CalibrationStep step() const { return spec_.step; }
  double value() const;  // signed turns for the spin
  QString message() const;
  void refresh();  // buttons, state and live panel from the context (the wizard calls it on Back)

 protected:
  QVBoxLayout* extraArea() const { return extra_; }
  virtual void valueChanged() {}

 private:
  void record();
  void showMessage(const QString& text, bool problem);
  void applyMeasured();  // a value typed after the recording corrects it
  bool angleKnown() const;  // a previous calibration places some of these mice: the spin angle is shown
  QString noAngleText() const;
  QString turnsCheckText(const LiveManeuver& l) const;
  // The typed distance / turns against what the counts say (CalibrationSteps::
  // typed_value_issue): a warning under the box, and a question at Next
  // that must be answered "use it" (the default keeps the page).
  QString typedValueWarning() const;
  QString rulerWarning() const;  // spin without a previous calibration: N against a ruler's radius
  bool confirmTypedValue();

  CalibrationContext* context_;
  ManeuverSpec spec_;
  QVBoxLayout* extra_ = nullptr;
  QDoubleSpinBox* value_ = nullptr;
  QDoubleSpinBox* duration_ = nullptr;
  QComboBox* direction_ = nullptr;
  QSpinBox* ruler_mouse_ = nullptr;       // spin: the mouse measured with a ruler…
  QDoubleSpinBox* ruler_cm_ = nullptr;    // …and its distance from the centre (0: not measured)
  QPushButton* record_ = nullptr;
  QPushButton* redo_ = nullptr;
  QLabel* state_ = nullptr;
  QLabel* message_ = nullptr;
  QProgressBar* distance_ = nullptr;
  QLabel* distance_text_ = nullptr;
  QLabel* straightness_ = nullptr;
  QLabel* angle_ = nullptr;
  QLabel* silent_ = nullptr;
  QLabel* paths_ = nullptr;        // spin: each mouse's path so far (cm)
  QLabel* turns_check_ = nullptr;  // spin, no previous calibration: the radii N implies, for a ruler
  QLabel* typed_check_ = nullptr;  // the typed value disagrees with the counts
  std::optional<double> confirmed_value_;  // used anyway, for this recording
  QTimer refresh_timer_;
};

}  // namespace odomice::ui
