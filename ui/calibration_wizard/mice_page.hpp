// SPDX-License-Identifier: GPL-3.0-or-later
// MicePage: which mice take part. Lists the devices of the wizard's origin
// (the simulator's, a recording's, or the live mice; a mouse that moves
// lights up — wiggle one to find it), mounting hints, and the robot drawn
// with the previous calibration's mice where it is known.
#pragma once

#include <QTimer>
#include <QWizardPage>

#include <vector>

class QLabel;
class QPushButton;
class QTableWidget;

namespace odomice::ui {

class CalibrationContext;
class RobotPicture;

class MicePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit MicePage(CalibrationContext* context, QWidget* parent = nullptr);
  bool isComplete() const override;
  bool validatePage() override;
  void initializePage() override;
  std::vector<std::size_t> checkedDevices() const;

 private:
  void reload();
  void refreshMotion();
  void updateHint();

  CalibrationContext* context_;
  QTableWidget* table_;
  QLabel* origin_;
  QLabel* hint_;
  QLabel* error_;
  QPushButton* from_recording_ = nullptr;
  RobotPicture* picture_;
  QTimer motion_timer_;
};

}  // namespace odomice::ui
