// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/residual_plot.hpp"

#include <algorithm>

#include "mouse_colors.hpp"
#include "tracking_session.hpp"

namespace odomice::ui {

ResidualPlot::ResidualPlot(const TrackingSession* session, QWidget* parent) : TimePlot(session, parent) {
  yAxis->setLabel(tr("residual (mm)"));
  legend->setWrap(3);  // threshold + mice in two rows above the plot: one row is clipped in the dock
  sourceChanged();
}

void ResidualPlot::rebuildGraphs() {
  const auto& history = session_->history();
  threshold_ = addGraph();
  threshold_->setName(tr("outlier threshold"));
  threshold_->setPen(QPen(QColor(90, 90, 90), 1.0, Qt::DashLine));
  for (std::size_t i = 0; i < history.mouse_count(); ++i) {
    QCPGraph* g = addGraph();
    g->setName(tr("mouse %1").arg(i + 1));
    g->setPen(QPen(mouse_color(i), 1.0));  // 1 px: wider pens stroke ~10x slower (bench_gui_live)
  }
}

void ResidualPlot::appendSteps(std::size_t from, std::size_t to) {
  const auto& history = session_->history();
  const auto& t = history.t_s();
  QVector<double> keys(t.begin() + long(from), t.begin() + long(to)), values(qsizetype(to - from));
  for (std::size_t s = from; s < to; ++s) values[qsizetype(s - from)] = history.threshold_m()[s] * 1e3;
  threshold_->addData(keys, values, true);
  for (std::size_t i = 0; i < history.mouse_count() && int(i) + 1 < graphCount(); ++i) {
    const auto& r = history.residual_m(i);
    for (std::size_t s = from; s < to; ++s) values[qsizetype(s - from)] = r[s] * 1e3;
    graph(int(i) + 1)->addData(keys, values, true);
  }
}

void ResidualPlot::rescaleValues() {
  // Enough to see the threshold, and every residual shown (a faulty mouse's
  // large residual is the point of the plot).
  bool found = false;
  QCPRange all;
  for (int g = 0; g < graphCount(); ++g) {
    const QCPRange r = graph(g)->getValueRange(found, QCP::sdBoth, xAxis->range());
    if (found) all.expand(r);
  }
  yAxis->setRange(0.0, std::max(all.upper * 1.1, 0.05));
}

}  // namespace odomice::ui
