// SPDX-License-Identifier: GPL-3.0-or-later
// UdevRuleDialog: shows the udev rule that hides the calibrated mice from the
// desktop (odomice/udev_rule.hpp, as `odomice udev-rule CAL.json` prints it),
// with Copy and Save…. Installing it needs root, so the dialog only hands the
// text over; the rule's own comments say where it goes.
#pragma once

#include <QDialog>

class QPlainTextEdit;

namespace odomice::ui {

class UdevRuleDialog : public QDialog {
  Q_OBJECT
 public:
  UdevRuleDialog(const QString& rule, const QString& calibration_name, QWidget* parent = nullptr);

  QString rule() const { return rule_; }
  // Writes the rule to `path` atomically; false (with `error` set) on failure.
  bool saveTo(const QString& path, QString* error) const;

 private:
  void save();

  QString rule_;
  QPlainTextEdit* text_ = nullptr;
};

}  // namespace odomice::ui
