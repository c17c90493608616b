// SPDX-License-Identifier: GPL-3.0-or-later
// LiveStatus: the status bar field of real-time sources. Live mice: what the
// reader lost (queue full, red: the path is wrong from there on) or
// delivered late (a note: the estimator places those frames). A robot's
// stream ("Connect to robot…"): its connection state, and a ring in the path
// view where each loss of the connection left a gap. Refreshed after every
// update and on its own 250 ms clock (a robot's connection changes state
// while no step comes). Hidden for recordings and the simulator.
#pragma once

#include <QObject>

#include <vector>

#include "odomice/mouse_model.hpp"

class QLabel;
class QStatusBar;

namespace odomice::ui {

class PathView;
class TrackingSession;

class LiveStatus : public QObject {
  Q_OBJECT
 public:
  // Adds its field to `bar`.
  LiveStatus(const TrackingSession* session, PathView* path_view, QStatusBar* bar);

  QLabel* label() const { return label_; }
  void refresh();
  void sourceChanged();  // forgets the previous robot's gaps

 private:
  const TrackingSession* session_;
  PathView* path_view_;
  QLabel* label_;
  std::vector<Vec2> gap_marks_;  // where the robot's connection was lost
};

}  // namespace odomice::ui
