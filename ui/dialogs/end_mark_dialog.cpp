// SPDX-License-Identifier: GPL-3.0-or-later
#include "dialogs/end_mark_dialog.hpp"

#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>

namespace odomice::ui {

std::optional<Vec2> ask_end_mark(QWidget* parent, const Vec2& initial_m) {
  QDialog dialog(parent);
  dialog.setWindowTitle(QObject::tr("Measured end position"));
  auto* form = new QFormLayout(&dialog);
  form->addRow(new QLabel(QObject::tr("Where the robot really stopped, measured from its start\n"
                                      "(x forward, y left of the start heading).")));
  auto spin = [&](double value) {
    auto* box = new QDoubleSpinBox(&dialog);
    box->setRange(-100.0, 100.0);
    box->setDecimals(4);
    box->setSingleStep(0.001);
    box->setSuffix(QObject::tr(" m"));
    box->setValue(value);
    return box;
  };
  auto* x = spin(initial_m.x);
  auto* y = spin(initial_m.y);
  x->setObjectName(QStringLiteral("end_x"));
  y->setObjectName(QStringLiteral("end_y"));
  form->addRow(QObject::tr("x:"), x);
  form->addRow(QObject::tr("y:"), y);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  return Vec2{x->value(), y->value()};
}

}  // namespace odomice::ui
