// Replot time of a one-hour path: every point vs the PathDecimator level the
// path view draws (QCPCurve has no adaptive sampling). Target: <= 16 ms
// (one 60 Hz frame) with an hour of data at 1 kHz, printed with the ratio.
//
// The path: an hour at 1 kHz (3.6 M poses) of a robot driving 0.2 m/s on
// overlapping loops inside 1.8 m × 1.4 m (a Lissajous figure), which is what
// a long run on a 3 × 2 m playfield looks like: it retraces itself.
// Both plots are 900 × 700 px, 1 px pen without antialiasing (what PathView uses for
// long paths), decimated at PathDecimator::kDrawTolerancePx; the time is
// QCustomPlot::replotTime() (drawing only), median of 15 replots.
#include <QApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <qcustomplot.h>

#include "path_decimator.hpp"

using odomice::ui::PathDecimator;

namespace {

constexpr std::size_t kPoints = 3'600'000;  // 1 h at 1 kHz
constexpr double kDtS = 1e-3;

double median_replot_ms(QCustomPlot& plot, int n = 15) {
  std::vector<double> times;
  for (int i = 0; i < n; ++i) {
    plot.replot(QCustomPlot::rpImmediateRefresh);
    times.push_back(plot.replotTime(false));
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

QCustomPlot* make_plot(double half_w, double half_h) {
  auto* plot = new QCustomPlot;
  plot->resize(900, 700);
  plot->xAxis->setLabel(QStringLiteral("x (m)"));
  plot->yAxis->setLabel(QStringLiteral("y (m)"));
  plot->xAxis->setRange(-half_w, half_w);
  plot->yAxis->setRange(-half_h, half_h);
  plot->show();
  plot->yAxis->setScaleRatio(plot->xAxis, 1.0);
  return plot;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  // Lissajous loop 1.8 m × 1.4 m; parameter rate chosen for ~0.2 m/s.
  std::vector<double> xs(kPoints), ys(kPoints);
  const double ax = 0.9, ay = 0.7, fx = 3.0, fy = 2.0;
  double s = 0.0;
  for (std::size_t i = 0; i < kPoints; ++i) {
    xs[i] = ax * std::sin(fx * s);
    ys[i] = ay * std::sin(fy * s + 0.5);
    const double speed = std::hypot(ax * fx * std::cos(fx * s), ay * fy * std::cos(fy * s + 0.5));
    s += 0.2 * kDtS / std::max(speed, 0.05);
  }

  // Decimate as the view does while the run grows (timed per point).
  PathDecimator decimator;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < kPoints; ++i) decimator.append(xs[i], ys[i]);
  const double append_ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / kPoints;

  QCustomPlot* full = make_plot(1.1, 0.9);
  QCustomPlot* decimated = make_plot(1.1, 0.9);
  const double m_per_px = full->xAxis->range().size() / full->axisRect()->width();
  for (QCustomPlot* plot : {full, decimated}) {
    auto* curve = new QCPCurve(plot->xAxis, plot->yAxis);
    curve->setPen(QPen(QColor(20, 70, 190), PathDecimator::kLongPathPenPx));
    curve->setAntialiased(false);  // as PathView does for long paths
    if (plot == full) {
      curve->setData(QVector<double>(xs.begin(), xs.end()), QVector<double>(ys.begin(), ys.end()));
    } else {
      std::vector<double> dx, dy;
      QElapsedTimer pick;
      pick.start();
      decimator.points(m_per_px, dx, dy, PathDecimator::kDrawTolerancePx);
      const double pick_ms = pick.nsecsElapsed() * 1e-6;
      curve->setData(QVector<double>(dx.begin(), dx.end()), QVector<double>(dy.begin(), dy.end()));
      std::printf("decimated level: tolerance %.2f mm (%.2f mm/px), %zu of %zu points; extracting it %.2f ms\n",
                  decimator.level_for(m_per_px, PathDecimator::kDrawTolerancePx).tolerance_m * 1e3, m_per_px * 1e3, dx.size(), kPoints, pick_ms);
    }
  }
  const double full_ms = median_replot_ms(*full, 3);
  // Why the view draws long paths with a 1 px pen: Qt's raster stroker is
  // an order of magnitude slower for wider lines.
  auto* wide = static_cast<QCPCurve*>(decimated->plottable(0));
  wide->setPen(QPen(QColor(20, 70, 190), 2));
  const double wide_ms = median_replot_ms(*decimated, 3);
  wide->setPen(QPen(QColor(20, 70, 190), PathDecimator::kLongPathPenPx));
  const double decimated_ms = median_replot_ms(*decimated);
  std::printf("append to PathDecimator: %.1f ns per point\n", append_ns);
  std::printf("replotTime, all %zu points: %.1f ms\n", kPoints, full_ms);
  std::printf("replotTime, decimated:      %.1f ms (target <= 16 ms: %s)\n", decimated_ms,
              decimated_ms <= 16.0 ? "met" : "MISSED");
  std::printf("replotTime, decimated, 2 px pen: %.1f ms\n", wide_ms);
  std::printf("ratio all/decimated: %.1fx\n", full_ms / decimated_ms);
  delete full;
  delete decimated;
  return decimated_ms <= 16.0 ? 0 : 1;
}
