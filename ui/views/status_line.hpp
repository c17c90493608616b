// SPDX-License-Identifier: GPL-3.0-or-later
// StatusLine: the window's status bar. Errors and warnings stay up for
// kKeepProblemMs against news the user did not ask for (end of a run, a
// background job); replies to the user's own actions show at once. Shows
// the recording mark, the coasting warning (no mouse trusted: the pose is
// guessed from the last motion — shown while steps coast and kCoastHoldMs
// after, so a short coast between two replots is still seen) and the
// current pose as permanent fields, and routes
// the core's warnings (any thread, odomice/log.hpp) to the bar: errors
// appear in the window, never only on stderr.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <cstddef>

#include "odomice/pose.hpp"

class QLabel;
class QStatusBar;
class QTimer;

namespace odomice::ui {

class StatusLine : public QObject {
  Q_OBJECT
 public:
  static constexpr int kKeepProblemMs = 30000;
  static constexpr int kCoastHoldMs = 3000;

  // Adds its permanent fields to `bar` (after any added before) and installs
  // the core's log handler (removed again by the destructor).
  explicit StatusLine(QStatusBar* bar);
  ~StatusLine() override;

  void showError(const QString& message);
  void showWarning(const QString& message);
  // Never hides an error or warning shown less than kKeepProblemMs ago.
  void showNews(const QString& message, int timeout_ms);
  // The answer to what the user just did (a file written, the A/B result).
  void showReply(const QString& message, int timeout_ms);
  void setRecording(bool on);
  void showPose(const Pose2& pose);
  // `now`: the newest step coasted; `coasted_steps`: how many steps of the
  // run did (a rise since the last call: a coast happened in between).
  void showCoasting(bool now, std::size_t coasted_steps);
  bool coastingShown() const;
  QLabel* coastingLabel() const { return coasting_; }

 private:
  QStatusBar* bar_;
  QLabel* recording_ = nullptr;
  QLabel* pose_ = nullptr;
  QLabel* coasting_ = nullptr;
  QTimer* coast_hold_ = nullptr;  // single shot: hides the warning kCoastHoldMs after the last coast
  bool coasting_now_ = false;
  std::size_t coasted_steps_ = 0;
  QElapsedTimer problem_shown_;
};

}  // namespace odomice::ui
