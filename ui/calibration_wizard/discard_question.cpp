// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/discard_question.hpp"

#include <QCoreApplication>
#include <QMessageBox>
#include <QPushButton>

namespace odomice::ui {

bool confirmDiscard(QWidget* parent, int maneuvers) {
  auto tr = [](const char* s, int n = -1) { return QCoreApplication::translate("CalibrationWizard", s, nullptr, n); };
  QMessageBox box(QMessageBox::Question, tr("Discard recordings?"),
                  maneuvers == 1 ? tr("Discard 1 recorded maneuver?")
                                 : tr("Discard %1 recorded maneuvers?").arg(maneuvers),
                  QMessageBox::NoButton, parent);
  box.setObjectName(QStringLiteral("discard_question"));
  box.setInformativeText(tr("Nothing is saved: the calibration in use stays as it was."));
  QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
  QPushButton* keep = box.addButton(tr("Keep"), QMessageBox::RejectRole);
  box.setDefaultButton(keep);
  box.setEscapeButton(keep);
  box.exec();
  return box.clickedButton() == discard;
}

}  // namespace odomice::ui
