// SPDX-License-Identifier: GPL-3.0-or-later
#include "dialogs/udev_rule_dialog.hpp"

#include <QClipboard>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFontDatabase>
#include <QGuiApplication>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "odomice/atomic_file.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/udev_rule.hpp"

namespace odomice::ui {

UdevRuleDialog::UdevRuleDialog(const QString& rule, const QString& calibration_name, QWidget* parent)
    : QDialog(parent), rule_(rule) {
  setWindowTitle(tr("Hide calibrated mice from the desktop"));
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(
      tr("With this udev rule installed, the mice of %1 no longer move the cursor; odomice still reads "
         "them. Install it as root (the comments say how), then replug the mice.")
          .arg(calibration_name),
      this);
  intro->setWordWrap(true);
  layout->addWidget(intro);
  text_ = new QPlainTextEdit(rule_, this);
  text_->setObjectName(QStringLiteral("udev_rule_text"));
  text_->setReadOnly(true);
  text_->setLineWrapMode(QPlainTextEdit::NoWrap);
  text_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  text_->setMinimumSize(720, 360);
  layout->addWidget(text_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  QPushButton* copy = buttons->addButton(tr("&Copy"), QDialogButtonBox::ActionRole);
  copy->setObjectName(QStringLiteral("udev_rule_copy"));
  QPushButton* save_button = buttons->addButton(tr("&Save…"), QDialogButtonBox::ActionRole);
  save_button->setObjectName(QStringLiteral("udev_rule_save"));
  connect(copy, &QPushButton::clicked, this, [this] { QGuiApplication::clipboard()->setText(rule_); });
  connect(save_button, &QPushButton::clicked, this, &UdevRuleDialog::save);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

bool UdevRuleDialog::saveTo(const QString& path, QString* error) const {
  if (Status st = write_file_atomically(path.toStdString(), rule_.toStdString()); !st) {
    if (error) *error = QString::fromStdString(st.error().message);
    return false;
  }
  return true;
}

void UdevRuleDialog::save() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save udev rule"),
                                                    QString::fromLatin1(kUdevHideRulePath).section(QLatin1Char('/'), -1),
                                                    tr("udev rules (*.rules)"));
  if (path.isEmpty()) return;
  QString error;
  if (!saveTo(path, &error)) QMessageBox::warning(this, tr("Save udev rule"), error);
}

}  // namespace odomice::ui
