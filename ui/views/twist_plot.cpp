// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/twist_plot.hpp"

#include <algorithm>
#include <cmath>

#include "tracking_session.hpp"

namespace odomice::ui {

TwistPlot::TwistPlot(const TrackingSession* session, QWidget* parent) : TimePlot(session, parent) {
  yAxis->setLabel(tr("speed (m/s)"));
  yAxis2->setVisible(true);
  yAxis2->setLabel(tr("turn rate (rad/s)"));
  sourceChanged();
}

void TwistPlot::rebuildGraphs() {
  speed_ = addGraph(xAxis, yAxis);
  speed_->setName(tr("speed"));
  speed_->setPen(QPen(QColor(20, 70, 190), 1.0));
  turn_rate_ = addGraph(xAxis, yAxis2);
  turn_rate_->setName(tr("turn rate"));
  turn_rate_->setPen(QPen(QColor(200, 90, 20), 1.0));
}

void TwistPlot::appendSteps(std::size_t from, std::size_t to) {
  const auto& history = session_->history();
  const auto& t = history.t_s();
  const QVector<double> keys(t.begin() + long(from), t.begin() + long(to));
  speed_->addData(keys, QVector<double>(history.speed_m_s().begin() + long(from), history.speed_m_s().begin() + long(to)), true);
  turn_rate_->addData(keys, QVector<double>(history.turn_rate_rad_s().begin() + long(from),
                                            history.turn_rate_rad_s().begin() + long(to)), true);
}

void TwistPlot::rescaleValues() {
  bool found = false;
  const QCPRange s = speed_->getValueRange(found, QCP::sdBoth, xAxis->range());
  yAxis->setRange(std::min(0.0, found ? s.lower : 0.0) , std::max(found ? s.upper * 1.1 : 0.0, 0.05));
  const QCPRange w = turn_rate_->getValueRange(found, QCP::sdBoth, xAxis->range());
  const double m = found ? std::max(std::abs(w.lower), std::abs(w.upper)) * 1.1 : 0.0;
  yAxis2->setRange(-std::max(m, 0.1), std::max(m, 0.1));
}

}  // namespace odomice::ui
