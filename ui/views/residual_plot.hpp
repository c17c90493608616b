// SPDX-License-Identifier: GPL-3.0-or-later
// ResidualPlot: each mouse's residual against the fitted twist (mm) over
// time, in the mouse's colour, with the step's outlier threshold.
#pragma once

#include "views/time_plot.hpp"

namespace odomice::ui {

class ResidualPlot : public TimePlot {
  Q_OBJECT
 public:
  explicit ResidualPlot(const TrackingSession* session, QWidget* parent = nullptr);

 protected:
  void rebuildGraphs() override;
  void appendSteps(std::size_t from, std::size_t to) override;
  void rescaleValues() override;

 private:
  QCPGraph* threshold_ = nullptr;
};

}  // namespace odomice::ui
