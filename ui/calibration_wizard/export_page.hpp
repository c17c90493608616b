// SPDX-License-Identifier: GPL-3.0-or-later
// ExportPage: the saved calibration exported for a robot's own runtime —
// a C header, the minimal JSON or a ROS 2 style YAML (calibration_export).
#pragma once

#include <QWizardPage>

#include "odomice/calibration_export.hpp"

class QLabel;

namespace odomice::ui {

class SavePage;

class ExportPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit ExportPage(SavePage* save, QWidget* parent = nullptr);
  void initializePage() override;
  // What the buttons do once a file was chosen; errors are shown and returned.
  Status exportTo(ExportFormat format, const QString& path);

 private:
  void ask(ExportFormat format);
  SavePage* save_;
  QLabel* saved_;
  QLabel* status_;
};

}  // namespace odomice::ui
