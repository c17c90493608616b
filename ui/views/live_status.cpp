// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/live_status.hpp"

#include <QLabel>
#include <QStatusBar>
#include <QTimer>

#include "remote/remote_source.hpp"
#include "tracking_session.hpp"
#include "views/path_view.hpp"

namespace odomice::ui {

LiveStatus::LiveStatus(const TrackingSession* session, PathView* path_view, QStatusBar* bar)
    : QObject(bar), session_(session), path_view_(path_view), label_(new QLabel(bar)) {
  label_->setObjectName(QStringLiteral("live_counters"));
  label_->setToolTip(tr("Live mice: frames lost because the reader's queue was full, and frames\n"
                        "delivered after a later frame of another mouse (placed by the estimator)"));
  label_->setVisible(false);
  bar->addPermanentWidget(label_);
  auto* timer = new QTimer(this);
  connect(timer, &QTimer::timeout, this, [this] {
    if (session_->realTime()) refresh();
  });
  timer->start(250);
}

void LiveStatus::sourceChanged() {
  if (gap_marks_.empty()) return;
  gap_marks_.clear();
  path_view_->setGapMarks(gap_marks_);
}

void LiveStatus::refresh() {
  if (session_->isOpen() && session_->spec().kind == SourceKind::remote) {
    // A robot's stream: read from the source itself (no batch comes while
    // the connection is down).
    const auto st = RemoteSource::latest_status();
    label_->setVisible(st.has_value());
    if (!st) return;
    while (gap_marks_.size() < st->gaps) {
      const Pose2 p = session_->history().pose();
      gap_marks_.push_back(Vec2{p.x_m, p.y_m});
      path_view_->setGapMarks(gap_marks_);
    }
    QString text = tr("%1   gaps: %2   frames lost: %3")
                       .arg(QString::fromStdString(st->state))
                       .arg(st->gaps)
                       .arg(st->dropped_frames);
    // A server that breaks docs/remote-protocol.md: say so, with the decoder's reason.
    if (st->bad_messages > 0) text += tr("   bad messages: %1").arg(st->bad_messages);
    label_->setText(text);
    label_->setToolTip(QString::fromStdString(st->last_bad_message));
    // Streaming, or a replay that finished: news, not trouble.
    label_->setStyleSheet(st->state.rfind("streaming", 0) == 0 || st->ended
                              ? QString()
                              : QStringLiteral("color: #c60; font-weight: bold"));
    return;
  }
  const auto counters = session_->liveCounters();
  label_->setVisible(session_->realTime() && counters.has_value());
  if (!counters) return;
  label_->setText(tr("lost (queue full): %1   late: %2").arg(counters->overflowed_frames).arg(counters->late_frames));
  label_->setStyleSheet(counters->overflowed_frames > 0 ? QStringLiteral("color: #c00; font-weight: bold") : QString());
}

}  // namespace odomice::ui
