// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/calibration_wizard.hpp"

#include "calibration_wizard/discard_question.hpp"
#include "calibration_wizard/drive_page.hpp"
#include "calibration_wizard/export_page.hpp"
#include "calibration_wizard/forward_page.hpp"
#include "calibration_wizard/lateral_page.hpp"
#include "calibration_wizard/mice_page.hpp"
#include "calibration_wizard/results_page.hpp"
#include "calibration_wizard/save_page.hpp"
#include "calibration_wizard/spin_page.hpp"
#include "calibration_wizard/step_panel.hpp"
#include "calibration_wizard/umbmark_page.hpp"

#include <utility>

namespace odomice::ui {
namespace {

// The machine's step each page stands for: Back moves the machine there,
// and an issue's step names the page to go back to.
constexpr std::pair<int, CalibrationStep> kPageSteps[] = {
    {CalibrationWizard::kMice, CalibrationStep::choose_mice},
    {CalibrationWizard::kForward, CalibrationStep::forward},
    {CalibrationWizard::kSpin, CalibrationStep::spin},
    {CalibrationWizard::kLateral, CalibrationStep::lateral},
    {CalibrationWizard::kDrive, CalibrationStep::drive},
    {CalibrationWizard::kResults, CalibrationStep::review},
    {CalibrationWizard::kSave, CalibrationStep::saved},
    {CalibrationWizard::kExport, CalibrationStep::saved},
    {CalibrationWizard::kUmbmark, CalibrationStep::saved},
};

}  // namespace

CalibrationStep CalibrationWizard::stepOf(int id) {
  for (const auto& [page, step] : kPageSteps)
    if (page == id) return step;
  return CalibrationStep::saved;
}

int CalibrationWizard::pageOf(CalibrationStep step) {
  if (step == CalibrationStep::solve) step = CalibrationStep::review;  // Results solves when entered
  for (const auto& [page, s] : kPageSteps)
    if (s == step) return page;
  return -1;
}

CalibrationWizard::CalibrationWizard(CalibrationOptions options, QWidget* parent)
    : QWizard(parent), context_(new CalibrationContext(std::move(options), this)) {
  setWindowTitle(tr("Calibrate the mice — %1").arg(QString::fromLatin1(to_string(context_->origin()))));
  setWizardStyle(QWizard::ClassicStyle);
  setOption(QWizard::NoBackButtonOnStartPage);
  setOption(QWizard::NoDefaultButton);  // Enter in a value box must not leave the page
  setPage(kMice, new MicePage(context_, this));
  setPage(kForward, new ForwardPage(context_, this));
  setPage(kSpin, new SpinPage(context_, this));
  setPage(kLateral, new LateralPage(context_, this));
  setPage(kDrive, new DrivePage(context_, this));
  setPage(kResults, new ResultsPage(context_, this));
  save_ = new SavePage(context_, this);
  setPage(kSave, save_);
  export_ = new ExportPage(save_, this);
  setPage(kExport, export_);
  umbmark_ = new UmbmarkPage(context_, save_, this);
  setPage(kUmbmark, umbmark_);
  panel_ = new StepPanel(context_, this);
  setSideWidget(panel_);
  connect(save_, &SavePage::saved, this, &CalibrationWizard::saved);
  connect(this, &QWizard::currentIdChanged, this, &CalibrationWizard::onPageChanged);
  resize(1100, 820);
}

CalibrationWizard::~CalibrationWizard() = default;

ManeuverPage* CalibrationWizard::maneuverPage(int id) const { return qobject_cast<ManeuverPage*>(page(id)); }

void CalibrationWizard::onPageChanged(int id) {
  if (id < 0) return;
  panel_->setCurrent(std::min<int>(id, kSave));
  // Once saved, leaving loses nothing: "Cancel" would make a user fear it does.
  setButtonText(QWizard::CancelButton, id >= kExport ? tr("Close") : tr("Cancel"));
  // Back onto an accepted step: the machine goes back too (its recording is
  // kept; a redo there replaces only that maneuver).
  if (id < last_id_ && context_->hasSteps() && id <= kDrive) {
    CalibrationSteps& s = context_->steps();
    if (s.step() != stepOf(id)) (void)s.back_to(stepOf(id));
  }
  last_id_ = id;
  if (auto* m = maneuverPage(id)) m->refresh();  // the machine may have moved (back_to) since it was shown
  if (auto* p = page(id)) emit p->completeChanged();
}

// Cancel, Esc and the window's close button all land here (QDialog's
// closeEvent keeps the window open when it is still visible afterwards).
void CalibrationWizard::reject() {
  if (const int n = context_->unsavedManeuvers(); n > 0 && !confirmDiscard(this, n)) return;
  if (context_->hasSteps()) context_->steps().cancel();  // writes nothing: the previous file stays as it was
  QWizard::reject();
}

}  // namespace odomice::ui
