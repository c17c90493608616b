// SPDX-License-Identifier: GPL-3.0-or-later
// ConnectDialog: "Connect to robot…" asks for the HOST:PORT of a robot's
// `odomice serve` (default 127.0.0.1:8765); only a well-formed address can
// be accepted.
#pragma once

#include <QDialog>
#include <QString>

#include <optional>

class QDialogButtonBox;
class QLabel;
class QLineEdit;

namespace odomice::ui {

class ConnectDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ConnectDialog(const QString& address, QWidget* parent = nullptr);
  QString address() const;
  QLineEdit* addressEdit() const { return edit_; }

  // True for HOST:PORT with a port in 1–65535 (or a ws:// URL with a port).
  static bool isValidAddress(const QString& address);
  // Runs the dialog; the address, or nothing when cancelled.
  static std::optional<QString> ask(QWidget* parent, const QString& current);

 private:
  QLineEdit* edit_;
  QLabel* hint_;
  QDialogButtonBox* buttons_;
};

}  // namespace odomice::ui
