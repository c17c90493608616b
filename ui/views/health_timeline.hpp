// SPDX-License-Identifier: GPL-3.0-or-later
// HealthTimeline: one row per calibrated mouse, coloured spans of its health
// over stream time (ok / outlier / lifted / too fast / noisy / dropped /
// unplugged, the colours of health_style.hpp), under the residual plot and
// on the same time axis (a TimePlot: follows the run, pans and zooms with
// the other time plots, the replay cursor, double-click seeks). A legend of
// the states sits above; hovering a span tells its mouse, state, times and
// reason.
//
// The spans come from the history's per-step health (HealthSpans merges
// equal consecutive steps: memory follows the changes of state, not the
// steps); a seek back or a new run rebuilds them with the other plots.
// Spans narrower than a pixel are drawn as one pixel in the most severe
// state among them, so a zoomed-out hour still shows each short fault.
#pragma once

#include "model/health_spans.hpp"
#include "views/time_plot.hpp"

namespace odomice::ui {

class HealthSpansPlottable;

class HealthTimeline : public TimePlot {
  Q_OBJECT
 public:
  explicit HealthTimeline(const TrackingSession* session, QWidget* parent = nullptr);

  const HealthSpans& spans() const { return spans_; }
  // Keeps this plot's axis rect under `above`'s (their y labels differ in
  // width; both get the wider margins), so both time axes line up.
  void alignWith(QCustomPlot* above);
  // What hovering shows at a point of the plot (empty: nothing there).
  QString describeAt(const QPointF& pixel) const;
  // Enough height for `mice` rows of `row_px`, the time axis and the legend.
  int preferredHeight(std::size_t mice, int row_px) const;
  QSize sizeHint() const override;  // rows of a line of text each

 protected:
  void rebuildGraphs() override;
  void appendSteps(std::size_t from, std::size_t to) override;
  void rescaleValues() override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  HealthSpans spans_;
  HealthSpansPlottable* plottable_ = nullptr;
};

}  // namespace odomice::ui
