// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/mice_page.hpp"

#include <algorithm>

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "calibration_wizard/robot_picture.hpp"
#include "calibration_wizard/wizard_context.hpp"
#include "mouse_colors.hpp"

namespace odomice::ui {

MicePage::MicePage(CalibrationContext* context, QWidget* parent) : QWizardPage(parent), context_(context) {
  setTitle(tr("Mice"));
  setSubTitle(tr("Choose the mice that take part. Every mouse you calibrate must be mounted for good now: "
                 "moving one afterwards needs a new calibration."));
  auto* layout = new QHBoxLayout(this);
  auto* left = new QVBoxLayout;
  origin_ = new QLabel(this);
  origin_->setWordWrap(true);
  left->addWidget(origin_);
  if (context_->origin() == WizardOrigin::recordings) {
    from_recording_ = new QPushButton(tr("List the mice of a recording…"), this);
    from_recording_->setObjectName(QStringLiteral("list_from_recording"));
    left->addWidget(from_recording_);
    connect(from_recording_, &QPushButton::clicked, this, [this] {
      const QString path = QFileDialog::getOpenFileName(this, tr("A recording of this calibration"), QString(),
                                                        tr("Recordings (*.yaml *.yml *.evemu *.events);;All files (*)"));
      if (path.isEmpty()) return;
      if (Status st = context_->loadDevicesFrom(path.toStdString()); !st)
        error_->setText(QString::fromStdString(st.error().message));
      reload();
    });
  }
  table_ = new QTableWidget(this);
  table_->setObjectName(QStringLiteral("mice_table"));
  table_->setColumnCount(4);
  table_->setHorizontalHeaderLabels({tr("Use"), tr("Name"), tr("USB port"), tr("udev DPI")});
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setMinimumHeight(150);
  left->addWidget(table_, 0);
  connect(table_, &QTableWidget::itemChanged, this, [this] {
    updateHint();
    emit completeChanged();
  });
  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("mice_error"));
  error_->setStyleSheet(QStringLiteral("color: #c00"));
  error_->setWordWrap(true);
  left->addWidget(error_);
  hint_ = new QLabel(this);
  hint_->setObjectName(QStringLiteral("mice_hint"));
  hint_->setWordWrap(true);
  hint_->setTextFormat(Qt::RichText);
  left->addWidget(hint_);
  left->addStretch(1);
  layout->addLayout(left, 3);
  picture_ = new RobotPicture(this);
  layout->addWidget(picture_, 2);

  motion_timer_.setInterval(100);
  connect(&motion_timer_, &QTimer::timeout, this, &MicePage::refreshMotion);
  reload();
}

void MicePage::initializePage() { reload(); }

void MicePage::reload() {
  switch (context_->origin()) {
    case WizardOrigin::simulator:
      origin_->setText(tr("Data: the built-in <b>simulator</b>. Each step has a button that performs its maneuver "
                          "on the simulated robot."));
      break;
    case WizardOrigin::recordings:
      origin_->setText(tr("Data: <b>recordings</b>, one file per step (record them with <i>odomice record</i> or the "
                          "main window's Record). First list the mice from one of them."));
      break;
    case WizardOrigin::live:
      origin_->setText(tr("Data: <b>live mice</b>. Wiggle a mouse: its row lights up."));
      break;
  }
  origin_->setTextFormat(Qt::RichText);
  const QSignalBlocker block(table_);
  table_->setRowCount(0);
  error_->setText(context_->devicesError());
  if (context_->hasSteps()) {
    const auto& devices = context_->steps().devices();
    const auto& chosen = context_->steps().chosen();
    table_->setRowCount(int(devices.size()));
    for (std::size_t i = 0; i < devices.size(); ++i) {
      auto* use = new QTableWidgetItem(QString::number(i + 1));
      use->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
      const bool on = chosen.empty() || std::find(chosen.begin(), chosen.end(), i) != chosen.end();
      use->setCheckState(on ? Qt::Checked : Qt::Unchecked);
      table_->setItem(int(i), 0, use);
      table_->setItem(int(i), 1, new QTableWidgetItem(QString::fromStdString(devices[i].name)));
      table_->setItem(int(i), 2, new QTableWidgetItem(QString::fromStdString(devices[i].port)));
      table_->setItem(int(i), 3, new QTableWidgetItem(devices[i].mouse_dpi ? QString::number(*devices[i].mouse_dpi)
                                                                           : tr("unknown")));
    }
    table_->resizeColumnsToContents();
  }
  std::vector<MouseModel> known;
  if (context_->previous()) known = context_->previous()->mice;
  picture_->setMice(known);
  picture_->setToolTip(known.empty() ? tr("The mice appear here at their calibrated poses after the calibration")
                                     : tr("The mice of the previous calibration"));
  if (context_->origin() == WizardOrigin::live) motion_timer_.start();
  updateHint();
  emit completeChanged();
}

std::vector<std::size_t> MicePage::checkedDevices() const {
  std::vector<std::size_t> out;
  for (int r = 0; r < table_->rowCount(); ++r)
    if (table_->item(r, 0) && table_->item(r, 0)->checkState() == Qt::Checked) out.push_back(std::size_t(r));
  return out;
}

void MicePage::updateHint() {
  const std::size_t n = checkedDevices().size();
  QString text = tr("<b>Mounting:</b> sensors flat and 1–3 mm above the floor (as on a desk), held rigidly; "
                    "3–4 mice spread as far apart as the robot allows — not all in one line; any angle is fine, "
                    "the calibration finds it.");
  if (n == 2)
    text += tr("<br><span style='color:#c00'><b>2 mice:</b> a scale error of one mouse looks exactly like a turn, "
               "so a faulty mouse cannot be found. Use 3 or more if you can.</span>");
  if (n == 1) text += tr("<br><span style='color:#c00'><b>1 mouse</b> cannot measure rotation: use 3 or more.</span>");
  hint_->setText(text);
}

void MicePage::refreshMotion() {
  if (!context_->hasSteps()) return;
  for (int r = 0; r < table_->rowCount(); ++r) {
    const bool moving = context_->movedRecently(std::size_t(r));
    for (int c = 0; c < table_->columnCount(); ++c)
      if (auto* item = table_->item(r, c)) item->setBackground(moving ? mouse_color(std::size_t(r)).lighter(130) : QBrush());
  }
}

bool MicePage::isComplete() const { return context_->hasSteps() && !checkedDevices().empty(); }

bool MicePage::validatePage() {
  CalibrationSteps& s = context_->steps();
  if (s.step() != CalibrationStep::choose_mice) return true;
  const std::vector<std::size_t> before = s.chosen(), now = checkedDevices();
  if (Status st = s.choose_mice(now); !st) {
    error_->setText(QString::fromStdString(st.error().message));
    return false;
  }
  if (before != now)  // other mice: the machine dropped every maneuver
    for (CalibrationStep m : {CalibrationStep::forward, CalibrationStep::spin, CalibrationStep::lateral, CalibrationStep::drive})
      context_->setState(m, StepState::todo);
  context_->setState(CalibrationStep::choose_mice, StepState::done);
  return true;
}

}  // namespace odomice::ui
