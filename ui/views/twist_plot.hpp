// SPDX-License-Identifier: GPL-3.0-or-later
// TwistPlot: the fitted body twist over time — speed (m/s, left axis) and
// turn rate (rad/s, right axis).
#pragma once

#include "views/time_plot.hpp"

namespace odomice::ui {

class TwistPlot : public TimePlot {
  Q_OBJECT
 public:
  explicit TwistPlot(const TrackingSession* session, QWidget* parent = nullptr);

 protected:
  void rebuildGraphs() override;
  void appendSteps(std::size_t from, std::size_t to) override;
  void rescaleValues() override;

 private:
  QCPGraph* speed_ = nullptr;
  QCPGraph* turn_rate_ = nullptr;
};

}  // namespace odomice::ui
