// SPDX-License-Identifier: GPL-3.0-or-later
// CalibrationWizard: the guided calibration (issue 6) as a QWizard whose
// pages only bind to the core's CalibrationSteps through one
// CalibrationContext: Mice → Forward push → Spin → Lateral push (optional)
// → Free drive (optional) → Results → Save → Export → UMBmark check.
// A side panel shows every step's state. Back revisits an accepted step
// (CalibrationSteps::back_to: its recording is kept until redone); Cancel
// ends the machine without writing, so the previous calibration is
// untouched; Save is the commit point.
#pragma once

#include <QWizard>

#include "calibration_wizard/wizard_context.hpp"

namespace odomice::ui {

class ExportPage;
class ManeuverPage;
class MicePage;
class ResultsPage;
class SavePage;
class StepPanel;
class UmbmarkPage;

class CalibrationWizard : public QWizard {
  Q_OBJECT
 public:
  enum PageId { kMice, kForward, kSpin, kLateral, kDrive, kResults, kSave, kExport, kUmbmark };

  // The one page <-> step map: the machine's step a page stands for
  // (kSave and after: saved), and the page of a step (-1 for cancelled).
  static CalibrationStep stepOf(int id);
  static int pageOf(CalibrationStep step);

  explicit CalibrationWizard(CalibrationOptions options, QWidget* parent = nullptr);
  ~CalibrationWizard() override;

  CalibrationContext* context() const { return context_; }
  StepPanel* stepPanel() const { return panel_; }
  ManeuverPage* maneuverPage(int id) const;
  ExportPage* exportPage() const { return export_; }
  UmbmarkPage* umbmarkPage() const { return umbmark_; }

  void reject() override;

 signals:
  // The calibration was written (the main window switches to it).
  void saved(const QString& path, const QString& surface);

 private:
  void onPageChanged(int id);

  CalibrationContext* context_;
  StepPanel* panel_;
  SavePage* save_;
  ExportPage* export_;
  UmbmarkPage* umbmark_;
  int last_id_ = kMice;
};

}  // namespace odomice::ui
