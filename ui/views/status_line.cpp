// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/status_line.hpp"

#include <QApplication>
#include <QLabel>
#include <QPointer>
#include <QStatusBar>
#include <QTimer>

#include <cmath>
#include <numbers>

#include "odomice/estimator.hpp"
#include "odomice/log.hpp"

namespace odomice::ui {

StatusLine::StatusLine(QStatusBar* bar) : QObject(bar), bar_(bar) {
  recording_ = new QLabel(bar);
  recording_->setStyleSheet(QStringLiteral("color: #c00; font-weight: bold"));
  pose_ = new QLabel(bar);
  coasting_ = new QLabel(tr("⚠ no mouse trusted — pose guessed from the last motion"), bar);
  coasting_->setObjectName(QStringLiteral("coasting_warning"));
  coasting_->setStyleSheet(QStringLiteral("color: #c00; font-weight: bold"));
  coasting_->setToolTip(tr("Every mouse is lifted, too fast, unplugged or left out: the pose goes on with the\n"
                           "last fitted motion for at most %1 s, then stands still. Expect an error from here.")
                            .arg(kCoastS, 0, 'f', 1));
  coasting_->setVisible(false);
  coast_hold_ = new QTimer(this);
  coast_hold_->setSingleShot(true);
  coast_hold_->setInterval(kCoastHoldMs);
  connect(coast_hold_, &QTimer::timeout, this, [this] {
    if (!coasting_now_) coasting_->setVisible(false);
  });
  bar->addPermanentWidget(recording_);
  bar->addPermanentWidget(coasting_);
  bar->addPermanentWidget(pose_);
  // The core's warnings (a recording cut off mid-frame, a clock that could
  // not be set, a live queue overflowing) come from any thread: queue them to
  // the GUI thread.
  QPointer<StatusLine> self(this);
  set_log_handler([self](LogLevel level, std::string_view message) {
    if (level < LogLevel::warning) return;
    const QString text = QString::fromUtf8(message.data(), qsizetype(message.size()));
    QMetaObject::invokeMethod(qApp, [self, text] {
      if (self) self->showWarning(text);
    }, Qt::QueuedConnection);
  });
}

StatusLine::~StatusLine() { set_log_handler({}); }

void StatusLine::showError(const QString& message) {
  bar_->showMessage(tr("Error: %1").arg(message), kKeepProblemMs);
  problem_shown_.start();
}

void StatusLine::showWarning(const QString& message) {
  bar_->showMessage(tr("Warning: %1").arg(message), kKeepProblemMs);
  problem_shown_.start();
}

void StatusLine::showNews(const QString& message, int timeout_ms) {
  if (problem_shown_.isValid() && problem_shown_.elapsed() < kKeepProblemMs && !bar_->currentMessage().isEmpty())
    return;
  bar_->showMessage(message, timeout_ms);
}

void StatusLine::showReply(const QString& message, int timeout_ms) { bar_->showMessage(message, timeout_ms); }

void StatusLine::setRecording(bool on) { recording_->setText(on ? tr("● REC") : QString()); }

void StatusLine::showCoasting(bool now, std::size_t coasted_steps) {
  const bool happened = now || coasted_steps > coasted_steps_;
  coasted_steps_ = coasted_steps;  // lower after a seek back: from there on
  coasting_now_ = now;
  if (happened) {
    coasting_->setVisible(true);
    coast_hold_->start();
  } else if (!coast_hold_->isActive()) {
    coasting_->setVisible(false);
  }
}

bool StatusLine::coastingShown() const { return !coasting_->isHidden(); }

void StatusLine::showPose(const Pose2& p) {
  pose_->setText(tr("x %1 m   y %2 m   φ %3°")
                     .arg(p.x_m, 0, 'f', 3)
                     .arg(p.y_m, 0, 'f', 3)
                     .arg(p.phi_rad * 180.0 / std::numbers::pi, 0, 'f', 1));
}

}  // namespace odomice::ui
