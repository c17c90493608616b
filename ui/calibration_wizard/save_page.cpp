// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/save_page.hpp"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include "calibration_wizard/surface_store.hpp"
#include "calibration_wizard/wizard_context.hpp"

namespace odomice::ui {

SavePage::SavePage(CalibrationContext* context, QWidget* parent) : QWizardPage(parent), context_(context) {
  setTitle(tr("Save"));
  setSubTitle(tr("Name the surface this calibration is for: mice read each surface differently, so teams keep "
                 "one calibration per surface and switch in the main window (Surface menu)."));
  setCommitPage(true);
  setButtonText(QWizard::CommitButton, tr("Save"));
  auto* form = new QFormLayout(this);
  surface_ = new QLineEdit(this);
  surface_->setObjectName(QStringLiteral("surface"));
  surface_->setPlaceholderText(tr("e.g. EUROBOT playfield, workshop floor"));
  form->addRow(tr("Surface:"), surface_);
  auto* row = new QHBoxLayout;
  path_ = new QLineEdit(this);
  path_->setObjectName(QStringLiteral("save_path"));
  auto* browse = new QPushButton(tr("Browse…"), this);
  row->addWidget(path_, 1);
  row->addWidget(browse);
  form->addRow(tr("File:"), row);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  form->addRow(note_);
  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("save_error"));
  error_->setStyleSheet(QStringLiteral("color: #c00"));
  error_->setWordWrap(true);
  form->addRow(error_);
  connect(surface_, &QLineEdit::textEdited, this, &SavePage::surfaceEdited);
  connect(surface_, &QLineEdit::textChanged, this, &QWizardPage::completeChanged);
  connect(path_, &QLineEdit::textEdited, this, [this] { path_chosen_ = true; updateNote(); emit completeChanged(); });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save calibration"), path_->text(), tr("Calibration (*.json)"));
    if (p.isEmpty()) return;
    path_->setText(p);
    path_chosen_ = true;
    updateNote();
  });
}

QString SavePage::surface() const { return surface_->text().trimmed(); }

void SavePage::initializePage() {
  const auto& previous = context_->previous();
  if (surface_->text().isEmpty())
    surface_->setText(previous && !previous->surface.empty() ? QString::fromStdString(previous->surface)
                                                             : tr("EUROBOT playfield"));
  if (path_->text().isEmpty()) surfaceEdited();
  updateNote();
}

// The file follows the surface name until the user picks one: the file the
// wizard was given for the previous calibration's surface (a re-check
// replaces it), the last file saved for that surface, or a new one.
void SavePage::surfaceEdited() {
  if (!path_chosen_) {
    const auto& previous = context_->previous();
    const QString given = QString::fromStdString(context_->steps().save_path());
    QString path = SurfaceStore().pathOf(surface());
    if (!given.isEmpty() && (!previous || QString::fromStdString(previous->surface) == surface())) path = given;
    path_->setText(path.isEmpty() ? SurfaceStore::defaultPath(surface()) : path);
  }
  updateNote();
}

void SavePage::updateNote() {
  const bool exists = QFileInfo::exists(path_->text());
  note_->setText(exists ? tr("Saving replaces this file (atomically). Until you press Save — and if you Cancel — "
                             "it stays exactly as it is.")
                        : tr("A new file. Nothing is written until you press Save."));
}

bool SavePage::isComplete() const { return !surface().isEmpty() && !path_->text().trimmed().isEmpty(); }

bool SavePage::validatePage() {
  CalibrationSteps& s = context_->steps();
  QDir().mkpath(QFileInfo(path_->text().trimmed()).absolutePath());
  s.set_save_path(path_->text().trimmed().toStdString());
  if (Status st = s.save(surface().toStdString()); !st) {
    error_->setText(QString::fromStdString(st.error().message));
    return false;
  }
  saved_path_ = path_->text().trimmed();
  SurfaceStore().add(surface(), saved_path_);
  context_->setState(CalibrationStep::saved, StepState::done);
  emit saved(saved_path_, surface());
  return true;
}

}  // namespace odomice::ui
