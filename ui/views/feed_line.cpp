// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/feed_line.hpp"

#include <QTimer>

namespace odomice::ui {

FeedLine::FeedLine(const TrackingSession* session, QWidget* parent) : QLabel(parent), session_(session) {
  setObjectName(QStringLiteral("feed_line"));
  setWordWrap(true);
  setStyleSheet(QStringLiteral("color: #555; background: #e8e8e8; padding: 2px 4px"));
  setVisible(false);
  auto* timer = new QTimer(this);
  connect(timer, &QTimer::timeout, this, &FeedLine::refresh);
  timer->start(kRecheckMs);
}

void FeedLine::refresh() {
  const double t = session_->streamTimeS() - session_->timeOriginS();
  QString why;
  switch (session_->feedState()) {
    case FeedState::running:
    case FeedState::closed: break;
    case FeedState::paused: why = tr("Paused: the mice's values are those at t = %1 s."); break;
    case FeedState::ended: why = tr("Replay ended: the mice's values are the last ones, at t = %1 s."); break;
    case FeedState::connection_lost: why = tr("Connection lost: the mice's values are those at t = %1 s."); break;
  }
  setVisible(!why.isEmpty());
  if (!why.isEmpty()) setText(why.arg(t, 0, 'f', 1));
}

}  // namespace odomice::ui
