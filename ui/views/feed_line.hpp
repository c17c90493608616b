// SPDX-License-Identifier: GPL-3.0-or-later
// FeedLine: one line above the mice table saying why its values are not
// current — "Paused", "Replay ended", "Connection lost" with the moment the
// values are from — hidden while the source runs. It re-reads the session
// on its own clock too: a lost connection or a pause sends no update.
#pragma once

#include <QLabel>

#include "tracking_session.hpp"

namespace odomice::ui {

class FeedLine : public QLabel {
  Q_OBJECT
 public:
  static constexpr int kRecheckMs = 250;
  explicit FeedLine(const TrackingSession* session, QWidget* parent = nullptr);

  void refresh();

 private:
  const TrackingSession* session_;
};

}  // namespace odomice::ui
