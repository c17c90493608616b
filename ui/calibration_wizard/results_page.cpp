// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/results_page.hpp"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QWizard>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "calibration_wizard/calibration_wizard.hpp"
#include "calibration_wizard/issue_advice.hpp"
#include "calibration_wizard/robot_picture.hpp"
#include "calibration_wizard/wizard_context.hpp"

namespace odomice::ui {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
// Residuals that show as 0.00 mm: an exactly determined fit (push + spin: 4
// equations, 4 unknowns per mouse), not agreement — a redundant maneuver
// leaves 0.07–0.35 mm with the simulator's count noise (results screenshot).
constexpr double kExactFitM = 5e-6;

// A maneuver's name in the sentences that send the user back to it.
QString page_title(CalibrationStep step) {
  switch (step) {
    case CalibrationStep::spin: return QObject::tr("spin");
    case CalibrationStep::lateral: return QObject::tr("lateral push");
    case CalibrationStep::drive: return QObject::tr("free drive");
    default: return QObject::tr("forward push");
  }
}

// "value ± sigma" with the unit's scale; σ unknown (NaN) shows as "± ?".
QString with_sigma(double value, double sigma, double scale, int decimals) {
  const QString s = std::isfinite(sigma) ? QString::number(sigma * scale, 'f', decimals) : QStringLiteral("?");
  return QStringLiteral("%1 ± %2").arg(value * scale, 0, 'f', decimals).arg(s);
}

QTableWidget* make_table(QWidget* parent, const QString& name, const QStringList& headers) {
  auto* t = new QTableWidget(parent);
  t->setObjectName(name);
  t->setColumnCount(int(headers.size()));
  t->setHorizontalHeaderLabels(headers);
  t->verticalHeader()->setVisible(false);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionMode(QAbstractItemView::NoSelection);
  return t;
}

}  // namespace

ResultsPage::ResultsPage(CalibrationContext* context, QWidget* parent) : QWizardPage(parent), context_(context) {
  setTitle(tr("Results"));
  setSubTitle(tr("The joint least-squares calibration of every mouse over all maneuvers. ± is one standard "
                 "deviation. Go Back to redo a maneuver marked “needs redo”."));
  auto* layout = new QVBoxLayout(this);
  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("solve_error"));
  error_->setStyleSheet(QStringLiteral("color: #c00"));
  error_->setWordWrap(true);
  error_->setTextFormat(Qt::RichText);
  layout->addWidget(error_);
  redo_ = new QPushButton(this);
  redo_->setObjectName(QStringLiteral("go_redo"));
  redo_->hide();
  layout->addWidget(redo_, 0, Qt::AlignLeft);
  connect(redo_, &QPushButton::clicked, this, [this] {
    if (!redo_step_ || !wizard()) return;
    const int target = CalibrationWizard::pageOf(*redo_step_);
    while (wizard()->currentId() > target) wizard()->back();
  });

  table_ = make_table(this, QStringLiteral("results_table"),
                      {tr("Mouse"), tr("θ (°)"), tr("x (cm)"), tr("y (cm)"), tr("c_x (counts/cm)"), tr("c_y (counts/cm)")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  layout->addWidget(table_, 0);
  axes_note_ = new QLabel(this);
  axes_note_->setObjectName(QStringLiteral("axes_note"));
  axes_note_->setWordWrap(true);
  layout->addWidget(axes_note_);

  auto* middle = new QHBoxLayout;
  picture_ = new RobotPicture(this);
  picture_->setObjectName(QStringLiteral("results_picture"));
  picture_->setToolTip(tr("The robot from above, x forward up: each mouse at its calibrated pose, nose along θ"));
  middle->addWidget(picture_, 2);
  auto* lists = new QVBoxLayout;
  auto* rbox = new QGroupBox(tr("Residual per maneuver (RMS over the mice)"), this);
  residuals_ = new QListWidget(rbox);
  residuals_->setObjectName(QStringLiteral("residuals"));
  residuals_->setWordWrap(true);
  (new QVBoxLayout(rbox))->addWidget(residuals_);
  lists->addWidget(rbox, 1);
  auto* wbox = new QGroupBox(tr("Warnings"), this);
  warnings_ = new QListWidget(wbox);
  warnings_->setObjectName(QStringLiteral("warnings"));
  warnings_->setWordWrap(true);
  (new QVBoxLayout(wbox))->addWidget(warnings_);
  lists->addWidget(wbox, 1);
  middle->addLayout(lists, 3);
  layout->addLayout(middle, 4);

  auto* dbox = new QGroupBox(tr("Difference to the previous calibration (new − old)"), this);
  differences_box_ = dbox;
  auto* dl = new QVBoxLayout(dbox);
  differences_note_ = new QLabel(dbox);
  differences_note_->setWordWrap(true);
  dl->addWidget(differences_note_);
  differences_ = make_table(dbox, QStringLiteral("differences"),
                            {tr("Mouse"), tr("Δθ (°)"), tr("Δx (mm)"), tr("Δy (mm)"), tr("Δc_x (%)"), tr("Δc_y (%)")});
  dl->addWidget(differences_);
  layout->addWidget(dbox, 2);
  differences_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
}

void ResultsPage::initializePage() {
  CalibrationSteps& s = context_->steps();
  error_->clear();
  redo_->hide();
  redo_step_.reset();
  if (s.step() == CalibrationStep::solve) {
    if (Status st = s.solve(CalibrationMethod::joint); !st)
      showSolveError(QString::fromStdString(st.error().message), s.solve_error());
    else
      context_->markFromResult();
  }
  showResult();
  emit completeChanged();
}

void ResultsPage::showSolveError(const QString& message, const std::optional<CalibrationIssue>& issue) {
  redo_step_ = context_->markSolveError(message, issue);
  QString what;
  if (redo_step_) {
    const QString name = page_title(*redo_step_);
    // A wrong typed value needs no new recording: correct it on the page.
    const bool value_only = issue && adviceFor(*issue).remedy == IssueRemedy::correct_value;
    what = value_only ? tr("<b>Correct the %1's measured value</b>: go back to its page (the button below, or "
                           "Back), type what you measured — no need to record it again — then come back here "
                           "with Next.").arg(name)
                      : tr("<b>Redo the %1</b>: go back to its page (the button below, or Back), press <i>Redo</i>, "
                           "record it again, then come back here with Next.").arg(name);
    redo_->setText(tr("Go back to the %1").arg(name));
    redo_->show();
  } else {
    what = tr("Go Back and check the maneuvers marked “needs redo”.");
  }
  error_->setText(tr("<b>No calibration: the solver cannot use these recordings.</b><br>%1<br>%2")
                      .arg(message.toHtmlEscaped(), what));
}

bool ResultsPage::isComplete() const {
  return context_->hasSteps() && context_->steps().result().has_value() &&
         context_->steps().step() == CalibrationStep::review;
}

void ResultsPage::showResult() {
  const auto& result = context_->steps().result();
  table_->setRowCount(0);
  residuals_->clear();
  warnings_->clear();
  differences_->setRowCount(0);
  // No result (the solve failed): no empty tables, only what to redo.
  table_->setVisible(result.has_value());
  differences_box_->setVisible(result.has_value());
  if (!result) {
    picture_->setMice({});
    axes_note_->clear();
    return;
  }
  const Calibration& cal = result->calibration;
  table_->setRowCount(int(cal.mice.size()));
  for (std::size_t i = 0; i < cal.mice.size(); ++i) {
    const MouseModel& m = cal.mice[i];
    const MouseSigma sg = i < result->sigma.size() ? result->sigma[i] : MouseSigma{NAN, {NAN, NAN}, {NAN, NAN}};
    const QStringList cells{QString::number(i + 1),
                            with_sigma(m.theta_rad, sg.theta_rad, kDegPerRad, 3),
                            with_sigma(m.position_m.x, sg.position_m.x, 100.0, 2),
                            with_sigma(m.position_m.y, sg.position_m.y, 100.0, 2),
                            with_sigma(m.counts_per_m.x, sg.counts_per_m.x, 0.01, 1),
                            with_sigma(m.counts_per_m.y, sg.counts_per_m.y, 0.01, 1)};
    for (int c = 0; c < cells.size(); ++c) table_->setItem(int(i), c, new QTableWidgetItem(cells[c]));
    table_->item(int(i), 0)->setToolTip(QString::fromStdString(m.device.name + " (" + m.device.port + ")"));
  }
  // Every mouse visible without scrolling.
  table_->resizeRowsToContents();
  int h = table_->horizontalHeader()->height() + 2 * table_->frameWidth();
  for (int r = 0; r < table_->rowCount(); ++r) h += table_->rowHeight(r);
  table_->setFixedHeight(h);
  axes_note_->setText(result->axes_tied
                          ? tr("<b>c_x = c_y was kept</b> for every mouse: without a lateral push the two axis "
                               "resolutions cannot be told apart (a stretch of the robot's lateral axis is invisible "
                               "to pushes, spins and driving). Go Back to the lateral push to calibrate them apart.")
                          : tr("Both axis resolutions of every mouse were calibrated (the lateral push separates them)."));
  for (const ManeuverResidual& r : result->residuals) {
    if (!r.used) {  // a mouse lifted off or went too fast: its warning says which and when
      residuals_->addItem(tr("%1: not used (see the warnings)").arg(QString::fromStdString(r.origin)));
      continue;
    }
    QStringList per;
    for (double v : r.per_mouse_m) per << QString::number(v * 1e3, 'f', 2);
    residuals_->addItem(tr("%1: %2 mm   (per mouse: %3 mm)")
                            .arg(QString::fromStdString(r.origin))
                            .arg(r.rms_m * 1e3, 0, 'f', 2)
                            .arg(per.join(QStringLiteral(", "))));
  }
  const bool exact = std::all_of(result->residuals.begin(), result->residuals.end(),
                                 [](const ManeuverResidual& r) { return !r.used || r.rms_m < kExactFitM; });
  if (exact)
    residuals_->addItem(tr("0 mm is no check here: a forward push and a spin give 4 numbers per mouse for its 4 "
                           "unknowns, so they fit exactly whatever happened. A free drive or a lateral push "
                           "adds the redundancy that makes this residual meaningful."));
  for (const CalibrationIssue& w : result->warnings) {
    auto* item = new QListWidgetItem(QString::fromStdString(w.message), warnings_);
    // The code rides along unseen: whoever reads the list (a test) can tell
    // the warnings apart without parsing what a person reads.
    item->setData(Qt::UserRole, QString::fromLatin1(to_string(w.code)));
  }
  if (result->warnings.empty()) warnings_->addItem(tr("none"));

  std::vector<MouseModel> previous;
  if (context_->previous()) previous = context_->previous()->mice;
  picture_->setMice(cal.mice, previous);
  const auto diffs = context_->steps().differences();
  if (!context_->previous()) {
    differences_note_->setText(tr("No previous calibration of this surface to compare with."));
    differences_->hide();
    return;
  }
  differences_->show();
  differences_note_->setText(tr("Compared with %1 (surface “%2”).")
                                 .arg(QString::fromStdString(context_->previousPath()),
                                      QString::fromStdString(context_->previous()->surface)));
  differences_->setRowCount(int(diffs.size()));
  for (std::size_t r = 0; r < diffs.size(); ++r) {
    const MouseDifference& d = diffs[r];
    QStringList cells{QString::number(d.mouse + 1)};
    if (d.previous < 0) {
      cells << tr("new mouse") << QString() << QString() << QString() << QString();
    } else {
      cells << QString::number(d.theta_rad * kDegPerRad, 'f', 3) << QString::number(d.position_m.x * 1e3, 'f', 2)
            << QString::number(d.position_m.y * 1e3, 'f', 2) << QString::number(d.counts_per_m_rel.x * 100, 'f', 2)
            << QString::number(d.counts_per_m_rel.y * 100, 'f', 2);
    }
    for (int c = 0; c < cells.size(); ++c) differences_->setItem(int(r), c, new QTableWidgetItem(cells[c]));
  }
}

}  // namespace odomice::ui
