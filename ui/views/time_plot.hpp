// SPDX-License-Identifier: GPL-3.0-or-later
// TimePlot: base of the plots over stream time (residuals, twist). Appends
// only the history's new steps to its QCPGraphs (which sample adaptively),
// shows the replay position as a vertical line, scrolls with the run (last
// kWindowS seconds) until the user pans or zooms, and shares its time axis
// with the other time plots (link()). A click asks to seek there. The axis
// labels time since TrackingSession::timeOriginS() (a live or remote run:
// its first frame, not the machine's uptime).
#pragma once

#include <qcustomplot.h>

namespace odomice::ui {

class TrackingSession;

class TimePlot : public QCustomPlot {
  Q_OBJECT
 public:
  static constexpr double kWindowS = 30.0;

  explicit TimePlot(const TrackingSession* session, QWidget* parent = nullptr);

  void refresh();        // after the session updated
  void sourceChanged();  // new run: rebuild the graphs
  void followTime();     // back to scrolling with the run
  static void link(TimePlot* a, TimePlot* b);

 signals:
  void seekRequested(double t_s);
  void timeRangeChanged(const QCPRange& range);

 protected:
  virtual void rebuildGraphs() = 0;
  // Adds history steps [from, to) to the graphs.
  virtual void appendSteps(std::size_t from, std::size_t to) = 0;
  virtual void rescaleValues() = 0;

  const TrackingSession* session_;

 private:
  void setTimeRange(const QCPRange& range);

  QCPItemStraightLine* cursor_ = nullptr;
  QCPAxisTicker* ticker_ = nullptr;  // an OriginTicker (time_plot.cpp), owned by xAxis
  std::size_t appended_ = 0;
  std::size_t revision_ = 0;  // the history's revision() the graphs were built from
  bool follow_time_ = true;
  bool syncing_ = false;
};

}  // namespace odomice::ui
