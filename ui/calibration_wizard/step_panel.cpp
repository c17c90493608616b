// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/step_panel.hpp"

#include <QLabel>
#include <QVBoxLayout>

#include "calibration_wizard/wizard_context.hpp"

namespace odomice::ui {
namespace {

QString colour(StepState s) {
  switch (s) {
    case StepState::todo: return QStringLiteral("#888888");
    case StepState::in_progress: return QStringLiteral("#0a64c8");
    case StepState::done: return QStringLiteral("#138a36");
    case StepState::needs_redo: return QStringLiteral("#c81e1e");
    case StepState::skipped: return QStringLiteral("#a07800");
  }
  return {};
}

}  // namespace

StepPanel::StepPanel(CalibrationContext* context, QWidget* parent) : QWidget(parent), context_(context) {
  setObjectName(QStringLiteral("step_panel"));
  auto* layout = new QVBoxLayout(this);
  const std::pair<CalibrationStep, QString> steps[] = {
      {CalibrationStep::choose_mice, tr("Mice")},       {CalibrationStep::forward, tr("Forward push")},
      {CalibrationStep::spin, tr("Spin")},              {CalibrationStep::lateral, tr("Lateral push (optional)")},
      {CalibrationStep::drive, tr("Free drive (optional)")}, {CalibrationStep::review, tr("Results")},
      {CalibrationStep::saved, tr("Save")},
  };
  for (const auto& [step, title] : steps) {
    auto* label = new QLabel(this);
    label->setTextFormat(Qt::RichText);
    label->setObjectName(QStringLiteral("state_%1").arg(QString::fromLatin1(odomice::to_string(step)).replace(QLatin1Char(' '), QLatin1Char('_'))));
    layout->addWidget(label);
    rows_.push_back({step, title, label});
  }
  layout->addStretch(1);
  setMinimumWidth(210);
  connect(context_, &CalibrationContext::changed, this, &StepPanel::refresh);
  refresh();
}

void StepPanel::setCurrent(int index) {
  current_ = index;
  refresh();
}

StepState StepPanel::stateOf(CalibrationStep step) const {
  if (!context_->hasSteps()) return StepState::todo;
  const CalibrationStep now = context_->steps().step();
  if (step == CalibrationStep::choose_mice) return now == CalibrationStep::choose_mice ? StepState::todo : StepState::done;
  if (step == CalibrationStep::review) {
    if (now == CalibrationStep::review || now == CalibrationStep::saved) return StepState::done;
    // A failed solve stays "needs redo" (its error as the note) until a
    // solve succeeds; otherwise the results are still to come.
    return context_->state(step) == StepState::needs_redo ? StepState::needs_redo : StepState::todo;
  }
  if (step == CalibrationStep::saved) return now == CalibrationStep::saved ? StepState::done : StepState::todo;
  return context_->state(step);
}

QString StepPanel::noteOf(CalibrationStep step) const {
  return context_->hasSteps() && stateOf(step) != StepState::todo ? context_->note(step) : QString();
}

void StepPanel::refresh() {
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const Row& r = rows_[i];
    const StepState s = stateOf(r.step);
    const bool current = int(i) == current_;
    r.label->setText(QStringLiteral("<span style='color:%1; font-size:14pt'>●</span> %2%3%4<br>"
                                    "<span style='color:%1'>&nbsp;&nbsp;&nbsp;&nbsp;%5</span>")
                         .arg(colour(s), current ? QStringLiteral("<b>") : QString(), r.title,
                              current ? QStringLiteral("</b>") : QString(), stateText(s)));
    r.label->setToolTip(noteOf(r.step));
  }
}

}  // namespace odomice::ui
