// SPDX-License-Identifier: GPL-3.0-or-later
// AbCompareAction: the A/B comparison. Asks for B (another calibration file
// and/or the other method), re-runs the current source as B on a worker
// thread (model/rerun.hpp: as `odomice track` does, up to the time shown)
// and overlays its path on the path view, with |A − B| at the end in the
// status line. One run at a time; a new source cancels a running one (its
// path must not be drawn over another run). Needs a source that can be
// re-run: a recording or the simulator, not live mice.
#pragma once

#include <QObject>
#include <QPointer>
#include <QString>

#include <atomic>
#include <memory>

#include "model/source_opening.hpp"

class QThread;
class QWidget;

namespace odomice::ui {

class AppSettings;
class PathView;
class StatusLine;
class TrackingSession;

class AbCompareAction : public QObject {
  Q_OBJECT
 public:
  AbCompareAction(const TrackingSession* session, AppSettings* settings, PathView* path_view, StatusLine* status,
                  QWidget* dialog_parent);
  ~AbCompareAction() override;  // cancels and joins a running re-run

  void ask();  // Analysis → A/B…: the dialogs, then runWith()
  void runWith(const SourceSpec& b, const QString& label);
  void cancel();  // the run's result is dropped

 signals:
  void finished(bool ok);  // B's path is drawn (or its error shown)

 private:
  bool refuse();  // shows why no run can start now

  const TrackingSession* session_;
  AppSettings* settings_;
  PathView* path_view_;
  StatusLine* status_;
  QWidget* dialog_parent_;
  QPointer<QThread> thread_;
  bool running_ = false;  // until its result (or error) is shown
  std::shared_ptr<std::atomic<bool>> cancel_;
};

}  // namespace odomice::ui
