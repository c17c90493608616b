#include "views/status_line.hpp"

#include <QApplication>
#include <QLabel>
#include <QPointer>
#include <QStatusBar>

#include <cmath>
#include <numbers>

#include "odomice/log.hpp"

namespace odomice::ui {

StatusLine::StatusLine(QStatusBar* bar) : QObject(bar), bar_(bar) {
  recording_ = new QLabel(bar);
  recording_->setStyleSheet(QStringLiteral("color: #c00; font-weight: bold"));
  pose_ = new QLabel(bar);
  bar->addPermanentWidget(recording_);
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

void StatusLine::showPose(const Pose2& p) {
  pose_->setText(tr("x %1 m   y %2 m   φ %3°")
                     .arg(p.x_m, 0, 'f', 3)
                     .arg(p.y_m, 0, 'f', 3)
                     .arg(p.phi_rad * 180.0 / std::numbers::pi, 0, 'f', 1));
}

}  // namespace odomice::ui
