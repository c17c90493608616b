// SPDX-License-Identifier: GPL-3.0-or-later
#include "dialogs/connect_dialog.hpp"

#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QUrl>
#include <QVBoxLayout>

namespace odomice::ui {

ConnectDialog::ConnectDialog(const QString& address, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Connect to robot"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Address of the robot's <tt>odomice serve</tt> (HOST:PORT):"), this));
  edit_ = new QLineEdit(address, this);
  edit_->setObjectName(QStringLiteral("robot_address"));
  edit_->setPlaceholderText(QStringLiteral("127.0.0.1:8765"));
  layout->addWidget(edit_);
  hint_ = new QLabel(this);
  hint_->setStyleSheet(QStringLiteral("color: #c00"));
  layout->addWidget(hint_);
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons_->button(QDialogButtonBox::Ok)->setText(tr("Connect"));
  layout->addWidget(buttons_);
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  const auto validate = [this] {
    const bool ok = isValidAddress(this->address());
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(ok);
    hint_->setText(ok ? QString() : tr("expected HOST:PORT, e.g. 127.0.0.1:8765"));
  };
  connect(edit_, &QLineEdit::textChanged, this, validate);
  validate();
}

QString ConnectDialog::address() const { return edit_->text().trimmed(); }

bool ConnectDialog::isValidAddress(const QString& address) {
  const QString a = address.trimmed();
  const QUrl url(a.startsWith(QLatin1String("ws://")) ? a : QStringLiteral("ws://") + a);
  return url.isValid() && !url.host().isEmpty() && url.port() >= 1 && url.port() <= 65535;
}

std::optional<QString> ConnectDialog::ask(QWidget* parent, const QString& current) {
  ConnectDialog dialog(current, parent);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  return dialog.address();
}

}  // namespace odomice::ui
