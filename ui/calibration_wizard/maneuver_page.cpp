// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/maneuver_page.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

#include "calibration_wizard/issue_advice.hpp"
#include "calibration_wizard/wizard_context.hpp"

namespace odomice::ui {
namespace {
constexpr int kRefreshMs = 100;  // the live panel: 10 updates per second are plenty to watch
}

ManeuverPage::ManeuverPage(CalibrationContext* context, ManeuverSpec spec, QWidget* parent)
    : QWizardPage(parent), context_(context), spec_(std::move(spec)) {
  setTitle(spec_.title);
  auto* layout = new QVBoxLayout(this);
  auto* text = new QLabel(spec_.instructions, this);
  text->setWordWrap(true);
  text->setTextFormat(Qt::RichText);
  layout->addWidget(text);
  extra_ = new QVBoxLayout;
  layout->addLayout(extra_);

  auto* form = new QFormLayout;
  if (!spec_.value_label.isEmpty()) {
    value_ = new QDoubleSpinBox(this);
    value_->setObjectName(QStringLiteral("value"));
    value_->setDecimals(spec_.decimals);
    value_->setRange(spec_.value_min, spec_.value_max);
    value_->setValue(spec_.value_default);
    value_->setSuffix(spec_.value_suffix);
    value_->setSingleStep(spec_.decimals >= 3 ? 0.01 : 1.0);
    form->addRow(spec_.value_label, value_);
    connect(value_, &QDoubleSpinBox::valueChanged, this, [this] { applyMeasured(); valueChanged(); refresh(); });
  }
  if (spec_.has_direction) {
    direction_ = new QComboBox(this);
    direction_->setObjectName(QStringLiteral("direction"));
    direction_->addItems({tr("counter-clockwise (seen from above)"), tr("clockwise (seen from above)")});
    form->addRow(tr("Direction:"), direction_);
    connect(direction_, &QComboBox::currentIndexChanged, this, [this] { applyMeasured(); valueChanged(); });
    // The ruler check of the turns (see turnsCheckText()), typed: one
    // mouse's distance from the centre of rotation.
    ruler_mouse_ = new QSpinBox(this);
    ruler_mouse_->setObjectName(QStringLiteral("ruler_mouse"));
    ruler_mouse_->setRange(1, 1);
    ruler_mouse_->setPrefix(tr("mouse "));
    ruler_cm_ = new QDoubleSpinBox(this);
    ruler_cm_->setObjectName(QStringLiteral("ruler_cm"));
    ruler_cm_->setRange(0, 100);
    ruler_cm_->setDecimals(1);
    ruler_cm_->setSuffix(tr(" cm"));
    ruler_cm_->setSpecialValueText(tr("not measured"));
    ruler_cm_->setToolTip(tr("Sensor to centre of rotation, measured with a ruler: checks the turns typed"));
    auto* ruler = new QHBoxLayout;
    ruler->addWidget(ruler_mouse_);
    ruler->addWidget(ruler_cm_, 1);
    form->addRow(tr("Ruler (optional):"), ruler);
    connect(ruler_mouse_, &QSpinBox::valueChanged, this, [this] { refresh(); });
    connect(ruler_cm_, &QDoubleSpinBox::valueChanged, this, [this] { refresh(); });
  }
  if (context_->origin() == WizardOrigin::simulator && spec_.simulated_duration_s > 0) {
    duration_ = new QDoubleSpinBox(this);
    duration_->setObjectName(QStringLiteral("duration"));
    duration_->setRange(5, 600);
    duration_->setDecimals(0);
    duration_->setValue(spec_.simulated_duration_s);
    duration_->setSuffix(tr(" s"));
    form->addRow(tr("Simulated driving time:"), duration_);
  }
  layout->addLayout(form);

  auto* buttons = new QHBoxLayout;
  record_ = new QPushButton(this);
  record_->setObjectName(QStringLiteral("record"));
  switch (context_->origin()) {
    case WizardOrigin::simulator: record_->setText(spec_.simulate_text); break;
    case WizardOrigin::recordings: record_->setText(tr("Choose the recording of this step…")); break;
    case WizardOrigin::live: record_->setText(tr("Start recording")); break;
  }
  redo_ = new QPushButton(tr("Redo"), this);
  redo_->setObjectName(QStringLiteral("redo"));
  redo_->setToolTip(tr("Discard this step's recording and record it again"));
  buttons->addWidget(record_);
  buttons->addWidget(redo_);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  connect(record_, &QPushButton::clicked, this, &ManeuverPage::record);
  connect(redo_, &QPushButton::clicked, this, [this] {
    confirmed_value_.reset();
    if (Status st = context_->redo(); !st) showMessage(QString::fromStdString(st.error().message), true);
    else showMessage(tr("Discarded: record it again."), false);
    refresh();
    emit completeChanged();
  });

  state_ = new QLabel(this);
  state_->setObjectName(QStringLiteral("state"));
  layout->addWidget(state_);

  // The live panel: the rows this step has (a spin shows its angle, a push
  // its distance and straightness, a drive its distance).
  auto* live = new QFormLayout;
  distance_ = new QProgressBar(this);
  distance_->setObjectName(QStringLiteral("distance_bar"));
  distance_->setTextVisible(false);
  distance_text_ = new QLabel(this);
  distance_text_->setObjectName(QStringLiteral("distance_text"));
  auto* bar = new QHBoxLayout;
  bar->addWidget(distance_, 1);
  bar->addWidget(distance_text_);
  live->addRow(spec_.step == CalibrationStep::drive ? tr("Distance driven:") : tr("Distance so far:"), bar);
  distance_text_->setToolTip(tr("The mice's mean path from their raw counts at their nominal resolution (udev "
                                "MOUSE_DPI, else 1000 dpi): a few per cent off until they are calibrated"));
  straightness_ = new QLabel(this);
  straightness_->setObjectName(QStringLiteral("straightness"));
  live->addRow(tr("Straightness:"), straightness_);
  angle_ = new QLabel(this);
  angle_->setObjectName(QStringLiteral("angle"));
  angle_->setWordWrap(true);
  live->addRow(tr("Angle turned:"), angle_);
  paths_ = new QLabel(this);
  paths_->setObjectName(QStringLiteral("mouse_paths"));
  paths_->setWordWrap(true);
  paths_->setToolTip(distance_text_->toolTip());
  live->addRow(tr("Each mouse slid:"), paths_);
  const bool push = spec_.step == CalibrationStep::forward || spec_.step == CalibrationStep::lateral;
  live->setRowVisible(0, spec_.step != CalibrationStep::spin);
  live->setRowVisible(1, push);
  live->setRowVisible(2, spec_.step == CalibrationStep::spin);
  live->setRowVisible(3, spec_.step == CalibrationStep::spin);
  layout->addLayout(live);
  silent_ = new QLabel(this);
  silent_->setObjectName(QStringLiteral("silent_warning"));
  silent_->setStyleSheet(QStringLiteral("color: #c00; font-weight: bold"));
  silent_->setWordWrap(true);
  layout->addWidget(silent_);
  turns_check_ = new QLabel(this);
  turns_check_->setObjectName(QStringLiteral("turns_check"));
  turns_check_->setWordWrap(true);
  turns_check_->setTextFormat(Qt::RichText);
  layout->addWidget(turns_check_);
  typed_check_ = new QLabel(this);
  typed_check_->setObjectName(QStringLiteral("typed_check"));
  typed_check_->setWordWrap(true);
  typed_check_->setStyleSheet(QStringLiteral("color: #b35900; font-weight: bold"));
  layout->addWidget(typed_check_);
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("message"));
  message_->setWordWrap(true);
  layout->addWidget(message_);
  if (spec_.optional && !spec_.skip_note.isEmpty()) {
    auto* skip = new QLabel(spec_.skip_note, this);
    skip->setWordWrap(true);
    skip->setStyleSheet(QStringLiteral("color: #555"));
    layout->addWidget(skip);
  }
  layout->addStretch(1);

  // States change outside a recording too (a failed solve marks this step,
  // Back returns here without initializePage); recordings refresh on the timer.
  connect(context_, &CalibrationContext::changed, this, [this] {
    if (!context_->busy()) refresh();
  });
  refresh_timer_.setInterval(kRefreshMs);
  connect(&refresh_timer_, &QTimer::timeout, this, &ManeuverPage::refresh);
  connect(context_, &CalibrationContext::maneuverEnded, this, [this](bool ok, const QString& message) {
    if (!isVisible() && context_->hasSteps() && context_->steps().step() != spec_.step) return;
    refresh_timer_.stop();
    showMessage(message, !ok);
    refresh();
    emit completeChanged();
  });
}

double ManeuverPage::value() const {
  if (!value_) return 0.0;
  double v = value_->value();
  if (direction_ && direction_->currentIndex() == 1) v = -v;
  return v;
}

QString ManeuverPage::message() const { return message_->text(); }

void ManeuverPage::showMessage(const QString& text, bool problem) {
  message_->setText(text);
  message_->setStyleSheet(problem ? QStringLiteral("color: #c00") : QString());
}

// The value typed after the recording stopped is the measured one (a tape
// measure reads after the push): the recorded maneuver takes it.
void ManeuverPage::applyMeasured() {
  if (!context_->hasSteps() || context_->busy()) return;
  CalibrationSteps& s = context_->steps();
  if (s.step() != spec_.step || !s.has_recording()) return;
  if (Status st = s.set_measured(value()); !st) return;
  // The solver blamed this step's typed value (a zero distance, a
  // resolution far off the DPI): the corrected value may be all it needed —
  // Results solves again and says. Problems the recording itself showed
  // (silent mouse, crooked push) stay.
  const auto cause = context_->cause(spec_.step);
  if (context_->state(spec_.step) == StepState::needs_redo && cause &&
      adviceFor(*cause).remedy == IssueRemedy::correct_value)
    context_->setState(spec_.step, StepState::done, tr("measured value corrected: Results will solve again"));
}

void ManeuverPage::initializePage() {
  message_->clear();
  refresh();
}

void ManeuverPage::cleanupPage() {
  if (context_->busy() && context_->hasSteps() && context_->steps().step() == spec_.step) {
    refresh_timer_.stop();
    context_->abortRun();
  }
  QWizardPage::cleanupPage();
}

void ManeuverPage::record() {
  if (!context_->hasSteps() || context_->steps().step() != spec_.step) return;
  confirmed_value_.reset();  // a new recording: its own counts to compare with
  Status st;
  if (context_->origin() == WizardOrigin::live && context_->busy()) {
    st = context_->stopLive(value());
  } else {
    if (context_->steps().has_recording()) (void)context_->redo();  // recording again replaces it
    switch (context_->origin()) {
      case WizardOrigin::simulator:
        st = context_->simulate(duration_ ? duration_->value() : value());
        break;
      case WizardOrigin::recordings: {
        const QString path = QFileDialog::getOpenFileName(this, tr("Recording of the %1").arg(title()), QString(),
                                                          tr("Recordings (*.yaml *.yml *.evemu *.events);;All files (*)"));
        if (path.isEmpty()) return;
        st = context_->replay(path.toStdString(), value());
        break;
      }
      case WizardOrigin::live:
        st = context_->startLive();
        break;
    }
    if (st && context_->busy()) {
      showMessage(context_->origin() == WizardOrigin::live ? tr("Recording… press Stop when the maneuver is done.")
                                                           : tr("Recording…"),
                  false);
      refresh_timer_.start();
    }
  }
  if (!st) showMessage(QString::fromStdString(st.error().message), true);
  refresh();
  emit completeChanged();
}

void ManeuverPage::refresh() {
  if (!context_->hasSteps()) return;
  const CalibrationSteps& steps = context_->steps();
  const StepState s = context_->state(spec_.step);
  const QString note = context_->note(spec_.step);
  state_->setText(tr("State: <b>%1</b>%2").arg(stateText(s), note.isEmpty() ? QString() : QStringLiteral(" — ") + note.toHtmlEscaped()));
  const bool here = steps.step() == spec_.step;
  const bool busy = context_->busy();
  record_->setEnabled(here && (!busy || context_->origin() == WizardOrigin::live));
  if (context_->origin() == WizardOrigin::live) record_->setText(busy ? tr("Stop recording") : tr("Start recording"));
  redo_->setEnabled(here && !busy && steps.has_recording());
  if (ruler_mouse_) ruler_mouse_->setMaximum(std::max<int>(1, int(steps.chosen().size())));
  typed_check_->setText(here && !busy ? typedValueWarning() : QString());

  LiveManeuver l = steps.live();
  const bool finished = !l.recording;
  if (!l.recording) {
    auto last = context_->lastLive(spec_.step);
    if (!last || busy) {
      distance_text_->clear();
      straightness_->clear();
      angle_->setText(spec_.step == CalibrationStep::spin && !angleKnown() ? noAngleText() : QString());
      paths_->clear();
      turns_check_->clear();
      silent_->clear();
      return;
    }
    l = *last;  // what the finished recording ended at
  }
  const double target = spec_.step == CalibrationStep::drive ? 0.0 : std::abs(value());
  if (target > 0) {
    distance_->setVisible(spec_.step != CalibrationStep::spin);
    distance_->setRange(0, int(std::lround(target * 1000)));  // mm: full at the measured distance
    distance_->setValue(std::min(distance_->maximum(), int(std::lround(l.distance_m * 1000))));
    distance_text_->setText(tr("≈ %1 m of %2 m").arg(l.distance_m, 0, 'f', 3).arg(target, 0, 'f', 3));
  } else {
    distance_->hide();
    distance_text_->setText(tr("≈ %1 m (mean of the mice)").arg(l.distance_m, 0, 'f', 3));
  }
  straightness_->setText(tr("%1 (1 = straight; below 0.98 the robot turned)").arg(l.straightness, 0, 'f', 3));
  if (std::isnan(l.angle_rad))
    angle_->setText(noAngleText());
  else
    angle_->setText(tr("%1° (%2 turns; from the previous calibration of these mice)")
                        .arg(l.angle_rad * 180 / M_PI, 0, 'f', 1)
                        .arg(l.angle_rad / (2 * M_PI), 0, 'f', 3));
  QStringList slid;
  for (std::size_t i = 0; i < l.mouse_path_m.size(); ++i)
    slid << tr("%1: %2 cm").arg(i + 1).arg(l.mouse_path_m[i] * 100, 0, 'f', 1);
  paths_->setText(slid.join(QStringLiteral(",  ")));
  turns_check_->setText(spec_.step == CalibrationStep::spin && finished ? turnsCheckText(l) : QString());
  QStringList silent;
  for (std::size_t m : l.silent_mice) silent << QString::number(m + 1);
  silent_->setText(silent.isEmpty() ? QString()
                                    : tr("Mouse %1 sends nothing while the others move: lifted? unplugged? "
                                         "Check it, then redo this step.").arg(silent.join(QStringLiteral(", "))));
}

bool ManeuverPage::angleKnown() const {
  // As CalibrationSteps::live(): a previous calibration holding one of the chosen mice (by port).
  if (!context_->hasSteps() || !context_->previous()) return false;
  const auto& s = context_->steps();
  for (std::size_t d : s.chosen())
    for (const MouseModel& m : context_->previous()->mice)
      if (!m.device.port.empty() && m.device.port == s.devices()[d].port) return true;
  return false;
}

QString ManeuverPage::noAngleText() const {
  return tr("not measurable yet. A mouse only counts how far it slides, not how far the robot turned: one "
            "turn slides a mouse 10 cm from the centre 63 cm, one at 5 cm only 31 cm. How far each mouse sits "
            "from the centre is what this spin measures, so the mice cannot tell the angle before it is done. "
            "<b>Rely on the laser spot</b>: stop when it is back on the wall mark after N turns.");
}

// After the spin, without a previous calibration: the turn count is the one
// number the mice cannot check (the spin's counts fit any N with positions
// scaled by 1/N), so show what N implies — each mouse's distance from the
// centre, path / (2πN) — for a ruler to confirm. With nominal resolutions
// that is a few per cent off; a wrong N is off by a factor (2 turns for 1: half).
QString ManeuverPage::turnsCheckText(const LiveManeuver& l) const {
  // The N the recording was stopped with (the box may have changed since).
  const auto& spin = context_->steps().maneuver(CalibrationStep::spin);
  const double turns = std::abs(spin ? spin->turns : value());
  if (angleKnown() || turns <= 0 || l.mouse_path_m.empty()) return {};
  QStringList r;
  for (std::size_t i = 0; i < l.mouse_path_m.size(); ++i)
    r << tr("%1: %2 cm").arg(i + 1).arg(l.mouse_path_m[i] / (2 * M_PI * turns) * 100, 0, 'f', 1);
  return tr("<b>Check the turns with a ruler:</b> with N = %1 the mice sit this far from the centre of rotation: "
            "%2 (from nominal resolutions, a few per cent off). Measure one, sensor to centre: if it is off by a "
            "factor (twice, half…), the turns were miscounted: type the N actually turned (no new spin needed).")
      .arg(turns, 0, 'g', 4)
      .arg(r.join(QStringLiteral(", ")));
}

// Without a previous calibration the ruler is the turns' only check: the
// mouse's path (nominal resolution, a few per cent off) over 2π × its
// measured radius.
QString ManeuverPage::rulerWarning() const {
  const auto& m = context_->steps().maneuver(spec_.step);
  const auto last = context_->lastLive(spec_.step);
  if (!ruler_cm_ || ruler_cm_->value() <= 0 || !m || !last || m->turns == 0) return {};
  const auto i = std::size_t(ruler_mouse_->value() - 1);
  if (i >= last->mouse_path_m.size()) return {};
  const double ruler_turns = last->mouse_path_m[i] / (2 * M_PI * ruler_cm_->value() * 1e-2);
  if (ruler_turns <= 0) return {};  // a mouse at the centre: nothing to compare
  if (std::abs(std::abs(m->turns) / ruler_turns - 1.0) <= kTypedValueTolerance) return {};
  return tr("You typed %1 turns, but mouse %2 slid %3 cm at %4 cm from the centre: ≈ %5 turns. "
            "Count the turns again (laser mark), or measure again.")
      .arg(std::abs(m->turns), 0, 'g', 4)
      .arg(i + 1)
      .arg(last->mouse_path_m[i] * 100, 0, 'f', 1)
      .arg(ruler_cm_->value(), 0, 'f', 1)
      .arg(ruler_turns, 0, 'f', 2);
}

QString ManeuverPage::typedValueWarning() const {
  const CalibrationSteps& s = context_->steps();
  const auto& m = s.maneuver(spec_.step);
  const auto counted = s.counted_value(spec_.step);
  if (m && !counted && m->kind == ManeuverKind::spin) return rulerWarning();
  if (!m || !counted || !s.typed_value_issue(spec_.step)) return {};
  if (m->kind == ManeuverKind::spin)
    return tr("You typed %1 turns, but the previous calibration of these mice measures %2 turns. "
              "Count the turns again (laser mark).")
        .arg(m->turns, 0, 'g', 4)
        .arg(counted->value, 0, 'f', 3);
  const double typed = std::abs(m->distance_m), off = typed / counted->value - 1.0;
  return tr("You typed %1 m, but the mice counted ≈ %2 m: %3 % %4 (at their %5). "
            "Measure the push again: a wrong distance makes every resolution and position wrong.")
      .arg(typed, 0, 'f', 3)
      .arg(counted->value, 0, 'f', 3)
      .arg(std::abs(off) * 100, 0, 'f', 0)
      .arg(off > 0 ? tr("more") : tr("less"))
      .arg(counted->from_previous ? tr("previous calibration") : tr("nominal DPI"));
}

bool ManeuverPage::confirmTypedValue() {
  const QString warning = typedValueWarning();
  if (warning.isEmpty() || confirmed_value_ == value()) return true;
  QMessageBox box(QMessageBox::Warning, tr("Check the value"), warning, QMessageBox::NoButton, this);
  box.setObjectName(QStringLiteral("typed_value_question"));
  const QString typed = spec_.step == CalibrationStep::spin ? tr("%1 turns").arg(std::abs(value()), 0, 'g', 4)
                                                            : tr("%1 m").arg(std::abs(value()), 0, 'f', 3);
  QPushButton* use = box.addButton(tr("Use %1").arg(typed), QMessageBox::AcceptRole);
  QPushButton* check = box.addButton(tr("Check again"), QMessageBox::RejectRole);
  box.setDefaultButton(check);  // Enter keeps the page: using a doubtful value takes a deliberate click
  box.setEscapeButton(check);
  box.exec();
  if (box.clickedButton() != use) return false;
  confirmed_value_ = value();
  return true;
}

bool ManeuverPage::isComplete() const {
  if (!context_->hasSteps() || context_->busy()) return false;
  const CalibrationSteps& s = context_->steps();
  if (s.step() != spec_.step) return true;  // already accepted (e.g. shown while going back)
  return s.has_recording() || spec_.optional;
}

bool ManeuverPage::validatePage() {
  CalibrationSteps& s = context_->steps();
  if (s.step() != spec_.step) return true;
  if (s.has_recording() && !confirmTypedValue()) return false;
  Status st = s.has_recording() ? s.next() : s.skip();
  if (!st) {
    showMessage(QString::fromStdString(st.error().message), true);
    return false;
  }
  if (!s.maneuver(spec_.step)) context_->setState(spec_.step, StepState::skipped);
  return true;
}

}  // namespace odomice::ui
