// SPDX-License-Identifier: GPL-3.0-or-later
// SavePage: the surface name and the file; "Save" (a commit page: no way
// back once saved) writes through CalibrationSteps::save (atomic). Until
// then — and on Cancel — the previous calibration file is untouched.
#pragma once

#include <QWizardPage>

class QLabel;
class QLineEdit;

namespace odomice::ui {

class CalibrationContext;

class SavePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit SavePage(CalibrationContext* context, QWidget* parent = nullptr);
  void initializePage() override;
  bool isComplete() const override;
  bool validatePage() override;
  QString savedPath() const { return saved_path_; }
  QString surface() const;

 signals:
  void saved(const QString& path, const QString& surface);

 private:
  void surfaceEdited();
  void updateNote();

  CalibrationContext* context_;
  QLineEdit* surface_;
  QLineEdit* path_;
  QLabel* note_;
  QLabel* error_;
  bool path_chosen_ = false;  // the user picked a file: the surface name no longer moves it
  QString saved_path_;
};

}  // namespace odomice::ui
