// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/umbmark_page.hpp"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "odomice/calibration_export.hpp"
#include "odomice/calibration_file.hpp"
#include "calibration_wizard/save_page.hpp"

namespace odomice::ui {
namespace {

// Millimetres: what a tape measure reads, and what a calibrated robot misses by.
QString mm(const Vec2& v) { return QStringLiteral("(%1, %2)").arg(v.x * 1e3, 0, 'f', 1).arg(v.y * 1e3, 0, 'f', 1); }

QDoubleSpinBox* mm_box(QWidget* parent, const QString& name) {
  auto* b = new QDoubleSpinBox(parent);
  b->setObjectName(name);
  b->setRange(-5000, 5000);
  b->setDecimals(1);
  b->setSuffix(QObject::tr(" mm"));
  return b;
}

}  // namespace

UmbmarkPage::UmbmarkPage(CalibrationContext* context, SavePage* save, QWidget* parent)
    : QWizardPage(parent), context_(context), save_(save) {
  setTitle(tr("Check: UMBmark"));
  setSubTitle(tr("Borenstein's UMBmark measures what is left of systematic odometry error. Optional: Finish "
                 "whenever you like."));
  auto* layout = new QVBoxLayout(this);
  auto* how = new QLabel(tr(
      "Mark the robot's start pose on the floor (tape at two corners). Drive a square of the side below: "
      "<b>clockwise</b> = a side, turn right 90°, four times; <b>counter-clockwise</b> = turning left. Do several "
      "runs of each (Borenstein: 5). After each run, measure where the robot's start-corner mark ended, in the "
      "start frame: x forward, y to the left of the start pose."), this);
  how->setWordWrap(true);
  how->setTextFormat(Qt::RichText);
  layout->addWidget(how);
  auto* form = new QFormLayout;
  side_ = new QDoubleSpinBox(this);
  side_->setObjectName(QStringLiteral("umbmark_side"));
  side_->setRange(0.2, 10.0);
  side_->setDecimals(2);
  side_->setValue(1.0);  // fits a 3 × 2 m EUROBOT table
  side_->setSuffix(tr(" m"));
  form->addRow(tr("Square side:"), side_);
  layout->addLayout(form);

  auto* buttons = new QHBoxLayout;
  const bool sim = context_->origin() == WizardOrigin::simulator;
  const bool live = context_->origin() == WizardOrigin::live;
  cw_ = new QPushButton(sim ? tr("Simulate a clockwise square") : live ? tr("Start a clockwise run") : tr("Clockwise run recording…"), this);
  cw_->setObjectName(QStringLiteral("umbmark_cw"));
  ccw_ = new QPushButton(sim ? tr("Simulate a counter-clockwise square") : live ? tr("Start a counter-clockwise run") : tr("Counter-clockwise run recording…"), this);
  ccw_->setObjectName(QStringLiteral("umbmark_ccw"));
  buttons->addWidget(cw_);
  buttons->addWidget(ccw_);
  if (live) {
    stop_ = new QPushButton(tr("Stop (robot at its end)"), this);
    stop_->setObjectName(QStringLiteral("umbmark_stop"));
    stop_->setEnabled(false);
    buttons->addWidget(stop_);
    connect(stop_, &QPushButton::clicked, this, [this] { (void)context_->stopLiveUmbmark(); });
  }
  buttons->addStretch(1);
  layout->addLayout(buttons);
  connect(cw_, &QPushButton::clicked, this, [this] { run(UmbmarkDirection::cw); });
  connect(ccw_, &QPushButton::clicked, this, [this] { run(UmbmarkDirection::ccw); });

  end_ = new QLabel(this);
  end_->setObjectName(QStringLiteral("umbmark_end"));
  end_->setWordWrap(true);
  layout->addWidget(end_);
  auto* measured = new QHBoxLayout;
  measured->addWidget(new QLabel(tr("Measured end (tape measure, start frame): x"), this));
  measured_x_ = mm_box(this, QStringLiteral("measured_x"));
  measured->addWidget(measured_x_);
  measured->addWidget(new QLabel(tr("y"), this));
  measured_y_ = mm_box(this, QStringLiteral("measured_y"));
  measured->addWidget(measured_y_);
  add_ = new QPushButton(tr("Add this run"), this);
  add_->setObjectName(QStringLiteral("umbmark_add"));
  add_->setEnabled(false);
  measured->addWidget(add_);
  measured->addStretch(1);
  layout->addLayout(measured);
  truth_note_ = new QLabel(this);
  truth_note_->setObjectName(QStringLiteral("umbmark_truth_note"));
  truth_note_->setWordWrap(true);
  truth_note_->setTextFormat(Qt::RichText);
  truth_note_->setStyleSheet(QStringLiteral("color: #555"));
  layout->addWidget(truth_note_);
  connect(add_, &QPushButton::clicked, this, &UmbmarkPage::addRun);

  runs_table_ = new QTableWidget(this);
  runs_table_->setObjectName(QStringLiteral("umbmark_runs"));
  runs_table_->setColumnCount(5);
  runs_table_->setHorizontalHeaderLabels({tr("Run"), tr("Direction"), tr("Odometry end x, y (mm)"),
                                          tr("Measured end x, y (mm)"), tr("Error x, y (mm)")});
  runs_table_->horizontalHeaderItem(4)->setToolTip(tr("Error = odometry end − measured end"));
  runs_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  runs_table_->verticalHeader()->setVisible(false);
  runs_table_->horizontalHeader()->setStretchLastSection(true);
  runs_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(runs_table_, 1);
  result_label_ = new QLabel(this);
  result_label_->setObjectName(QStringLiteral("umbmark_result"));
  result_label_->setWordWrap(true);
  result_label_->setTextFormat(Qt::RichText);
  layout->addWidget(result_label_);
  connect(context_, &CalibrationContext::umbmarkEnded, this, &UmbmarkPage::ended);
}

void UmbmarkPage::initializePage() {
  auto loaded = load_calibration(save_->savedPath().toStdString());
  calibration_.reset();
  if (!loaded) {
    end_->setText(QString::fromStdString(loaded.error().message));
    return;
  }
  calibration_ = std::move(*loaded);
  if (auto kept = umbmark_of(*calibration_); kept && *kept) {
    runs_ = (**kept).runs;
    result_ = **kept;
  }
  showRuns();
}

void UmbmarkPage::cleanupPage() {
  context_->abortRun();
  cw_->setEnabled(true);
  ccw_->setEnabled(true);
  if (stop_) stop_->setEnabled(false);
  QWizardPage::cleanupPage();
}

void UmbmarkPage::run(UmbmarkDirection direction) {
  if (!calibration_) return;
  std::string recording;
  if (context_->origin() == WizardOrigin::recordings) {
    const QString path = QFileDialog::getOpenFileName(this, tr("Recording of the run"), QString(),
                                                      tr("Recordings (*.yaml *.yml *.evemu *.events);;All files (*)"));
    if (path.isEmpty()) return;
    recording = path.toStdString();
  }
  pending_.reset();
  add_->setEnabled(false);
  end_->setText(tr("Running…"));
  cw_->setEnabled(false);
  ccw_->setEnabled(false);
  if (stop_) stop_->setEnabled(true);
  if (Status st = context_->runUmbmark(direction, side_->value(), *calibration_, recording); !st) {
    end_->setText(QString::fromStdString(st.error().message));
    cw_->setEnabled(true);
    ccw_->setEnabled(true);
    if (stop_) stop_->setEnabled(false);
  }
}

void UmbmarkPage::ended(bool ok, const QString& message, const UmbmarkRunEnd& run) {
  cw_->setEnabled(true);
  ccw_->setEnabled(true);
  if (stop_) stop_->setEnabled(false);
  if (!ok) {
    end_->setText(message);
    return;
  }
  pending_ = run;
  QString text = tr("%1 run: odometry says the robot ended at %2 mm. Measure the true end and add the run.")
                     .arg(run.direction == UmbmarkDirection::cw ? tr("Clockwise") : tr("Counter-clockwise"), mm(run.estimated_end_m));
  if (run.true_end_m) {  // the simulator knows where it really ended: what a tape measure would give
    measured_x_->setValue(run.true_end_m->x * 1e3);
    measured_y_->setValue(run.true_end_m->y * 1e3);
    truth_note_->setText(tr("Filled in with the <b>simulator's true end</b> of this run (on live mice you measure "
                            "it with a tape and type it here). You can overwrite it before adding the run."));
  } else {
    truth_note_->clear();
  }
  end_->setText(text);
  add_->setEnabled(true);
}

void UmbmarkPage::addRun() {
  if (!pending_ || !calibration_) return;
  runs_.push_back(UmbmarkRun{pending_->direction, pending_->estimated_end_m,
                             Vec2{measured_x_->value() / 1e3, measured_y_->value() / 1e3}});
  pending_.reset();
  add_->setEnabled(false);
  truth_note_->clear();
  auto r = evaluate_umbmark(runs_, side_->value());
  if (r) {
    r->checked = iso8601_utc_now();
    result_ = *r;
    calibration_ = with_umbmark(*calibration_, *r);
    if (Status st = save_calibration(*calibration_, save_->savedPath().toStdString()); !st)
      end_->setText(QString::fromStdString(st.error().message));
  }
  showRuns();
}

void UmbmarkPage::showRuns() {
  runs_table_->setRowCount(int(runs_.size()));
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const UmbmarkRun& r = runs_[i];
    const Vec2 e{r.estimated_end_m.x - r.measured_end_m.x, r.estimated_end_m.y - r.measured_end_m.y};
    const QStringList cells{QString::number(i + 1), QString::fromLatin1(to_string(r.direction)), mm(r.estimated_end_m),
                            mm(r.measured_end_m), mm(e)};
    for (int c = 0; c < cells.size(); ++c) runs_table_->setItem(int(i), c, new QTableWidgetItem(cells[c]));
  }
  std::size_t cw = 0, ccw = 0;
  for (const UmbmarkRun& r : runs_) ++(r.direction == UmbmarkDirection::cw ? cw : ccw);
  if (!result_ || cw == 0 || ccw == 0) {
    result_label_->setText(tr("Runs so far: %1 clockwise, %2 counter-clockwise. E_max,syst needs at least one of each.")
                               .arg(cw).arg(ccw));
    return;
  }
  result_label_->setText(
      tr("Centres of gravity of the errors: clockwise %1 mm (r = %2 mm), counter-clockwise %3 mm (r = %4 mm).<br>"
         "<b>E_max,syst = %5 mm</b> — the larger of the two; kept in %6.")
          .arg(mm(result_->cg_cw_m))
          .arg(result_->r_cg_cw_m * 1e3, 0, 'f', 1)
          .arg(mm(result_->cg_ccw_m))
          .arg(result_->r_cg_ccw_m * 1e3, 0, 'f', 1)
          .arg(result_->e_max_syst_m * 1e3, 0, 'f', 1)
          .arg(save_->savedPath().toHtmlEscaped()));
}

}  // namespace odomice::ui
