// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/export_page.hpp"

#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "odomice/atomic_file.hpp"
#include "odomice/calibration_file.hpp"
#include "calibration_wizard/save_page.hpp"

namespace odomice::ui {

ExportPage::ExportPage(SavePage* save, QWidget* parent) : QWizardPage(parent), save_(save) {
  setTitle(tr("Saved — export"));
  setSubTitle(tr("Export the calibration for the robot's own software, or go on to check it with UMBmark."));
  auto* layout = new QVBoxLayout(this);
  saved_ = new QLabel(this);
  saved_->setObjectName(QStringLiteral("saved_path"));
  saved_->setWordWrap(true);
  layout->addWidget(saved_);
  const std::pair<ExportFormat, QString> formats[] = {
      {ExportFormat::c_header, tr("C header (C99 / C++17, for firmware)…")},
      {ExportFormat::json, tr("JSON (the calibration fields only)…")},
      {ExportFormat::yaml, tr("YAML (ROS 2 parameter file)…")},
  };
  for (const auto& [format, text] : formats) {
    auto* b = new QPushButton(text, this);
    b->setObjectName(QStringLiteral("export_%1").arg(int(format)));
    layout->addWidget(b);
    connect(b, &QPushButton::clicked, this, [this, f = format] { ask(f); });
  }
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("export_status"));
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addStretch(1);
}

void ExportPage::initializePage() {
  saved_->setText(tr("Saved as <b>%1</b> (surface “%2”).").arg(save_->savedPath().toHtmlEscaped(), save_->surface().toHtmlEscaped()));
}

void ExportPage::ask(ExportFormat format) {
  const QString suffix = format == ExportFormat::c_header ? QStringLiteral("h")
                         : format == ExportFormat::json   ? QStringLiteral("json")
                                                          : QStringLiteral("yaml");
  const QString base = QFileInfo(save_->savedPath()).path() + QLatin1Char('/') + QFileInfo(save_->savedPath()).completeBaseName();
  const QString path = QFileDialog::getSaveFileName(this, tr("Export calibration"), base + QStringLiteral("-export.") + suffix);
  if (!path.isEmpty()) (void)exportTo(format, path);
}

Status ExportPage::exportTo(ExportFormat format, const QString& path) {
  const std::string source = save_->savedPath().toStdString();
  auto text = read_calibration_text(source);
  Status st;
  if (!text) {
    st = std::move(text).error();
  } else if (auto cal = parse_calibration(*text, source); !cal) {
    st = std::move(cal).error();
  } else {
    st = write_file_atomically(path.toStdString(),
                               export_calibration(*cal, format, *text, QFileInfo(save_->savedPath()).fileName().toStdString()));
  }
  status_->setText(st ? tr("Written: %1").arg(path) : QString::fromStdString(st.error().message));
  status_->setStyleSheet(st ? QString() : QStringLiteral("color: #c00"));
  return st;
}

}  // namespace odomice::ui
