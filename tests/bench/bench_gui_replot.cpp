// SPDX-License-Identifier: MIT
// Replot time of a one-hour path: every point vs the PathDecimator level the
// path view draws (QCPCurve has no adaptive sampling). Target: <= 16 ms
// (one 60 Hz frame) with an hour of data at 1 kHz, printed with the ratio.
//
// The path: an hour at 1 kHz (3.6 M poses) of a robot driving 0.2 m/s on
// overlapping loops inside 1.8 m × 1.4 m (a Lissajous figure), which is what
// a long run on a 3 × 2 m playfield looks like: it retraces itself.
// Both plots are 900 × 700 px, 1 px pen without antialiasing (what PathView uses for
// long paths), decimated at PathDecimator::kDrawTolerancePx; the time is
// QCustomPlot::replotTime() (drawing only), median of 15 replots. A third
// plot strokes what the view strokes: that level through CachedCurve::show,
// whose sleeve keeps the points needed for <= 0.5 px of deviation.
//
// Then the whole path view as the window shows it (PathView fed through
// TrackingSession::showSteps): the estimated path, the true path (100 Hz,
// as the simulator gives it), 4 mouse tracks (the last 2 min: the default),
// outlier marks, start, robot and heading — drawn from PathDecimator levels
// and cached images (CachedCurve) as the view does. Measured: a replot as on
// a tick (view range unchanged: blits + new points), a pan (range moved by
// a pixel: every curve stroked again) and a zoom, each also with the whole
// mouse tracks, without the image cache, and with every point of every
// curve. Besides replotTime (wall), the GUI thread's CPU time per replot
// (this machine is shared: wall time includes waiting for a core).
#include <QApplication>
#include <QElapsedTimer>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <qcustomplot.h>

#include "odomice/simulator.hpp"
#include "model/path_decimator.hpp"
#include "model/step_batch.hpp"
#include "tracking_session.hpp"
#include "views/cached_curve.hpp"
#include "views/path_view.hpp"

using odomice::ui::CachedCurve;
using odomice::ui::PathDecimator;

namespace {

double batch_phi(const std::vector<double>& xs, const std::vector<double>& ys, std::size_t i) {
  const std::size_t j = std::min(i + 1, xs.size() - 1);
  return std::atan2(ys[j] - ys[i], xs[j] - xs[i]);
}

constexpr std::size_t kPoints = 3'600'000;  // 1 h at 1 kHz
constexpr double kDtS = 1e-3;

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

struct ReplotTimes {
  double wall_ms = 0, cpu_ms = 0;
};

// Median replotTime and median thread CPU time of n replots; `before` runs
// before each replot (a pan, a zoom), untimed.
template <class Before>
ReplotTimes median_replot(QCustomPlot& plot, int n, Before before) {
  std::vector<double> wall, cpu;
  for (int i = 0; i < n; ++i) {
    before(i);
    const double c0 = thread_cpu_ms();
    plot.replot(QCustomPlot::rpImmediateRefresh);
    cpu.push_back(thread_cpu_ms() - c0);
    wall.push_back(plot.replotTime(false));
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

double median_replot_ms(QCustomPlot& plot, int n = 15) {
  return median_replot(plot, n, [](int) {}).wall_ms;
}

void print_row(const char* what, ReplotTimes t) {
  std::printf("  %-44s replotTime %6.1f ms  (CPU %6.1f ms)%s\n", what, t.wall_ms, t.cpu_ms,
              t.wall_ms <= 16.0 ? "" : "  > 16 ms");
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

// The whole PathView with an hour of 1 kHz steps along (xs, ys).
// Returns false when the decimated view misses the target.
bool bench_whole_view(const std::vector<double>& xs, const std::vector<double>& ys) {
  using namespace odomice;
  using namespace odomice::ui;
  const auto mice = calibration_of(default_simulated_robot()).mice;
  const std::size_t k = std::min<std::size_t>(mice.size(), 4);
  std::vector<MouseModel> four(mice.begin(), mice.begin() + long(k));
  StepBatch batch(k);
  std::vector<TimedPose> truth;
  batch.steps.reserve(kPoints);
  for (std::size_t i = 0; i < kPoints; ++i) {
    const std::size_t j = std::min(i + 1, kPoints - 1);
    StepRow row;
    row.t_s = 1.0 + double(i) * kDtS;
    row.pose = {xs[i], ys[i], std::atan2(ys[j] - ys[i], xs[j] - xs[i])};
    row.duration_s = kDtS;
    row.threshold_m = 1e-4;
    batch.steps.push_back(row);
    // A faulty mouse 3 now and then: an outlier episode every 10 s.
    for (std::size_t m = 0; m < k; ++m) {
      batch.residual_m.push_back(1e-5);
      batch.health.push_back(MouseHealth::ok);
      batch.outlier.push_back(m == 2 && i % 10000 < 50 ? 1 : 0);
    }
    if (i % 10 == 0) truth.push_back({row.t_s, {xs[i] + 0.002, ys[i] - 0.002, row.pose.phi_rad}});
  }
  TrackingSession session;
  PathView view(&session);
  view.resize(900, 700);
  view.show();
  QObject::connect(&session, &TrackingSession::sourceChanged, &view, &PathView::sourceChanged);  // as MainWindow does
  session.showSteps(four, std::move(batch), truth);
  view.refresh();
  QCoreApplication::processEvents();
  std::size_t marks = session.history().outliers().size();
  std::printf("\nwhole path view: path + truth (%zu poses) + %zu mouse tracks + %zu outlier steps (%zu marks drawn) + start/robot/heading\n",
              truth.size(), k, marks, view.drawnOutlierMarks());
  std::printf("drawn path points (decimated): %zu of %zu\n", view.drawnPathPoints(), kPoints);
  QElapsedTimer refresh_timer;
  refresh_timer.start();
  for (int i = 0; i < 5; ++i) view.refresh();  // choosing levels + feeding the curves, per tick
  const double refresh_ms = refresh_timer.nsecsElapsed() * 1e-6 / 5;
  std::printf("PathView refresh (levels + new points), per tick: %.2f ms\n", refresh_ms);

  auto curves = [&view] {
    std::vector<CachedCurve*> all;
    for (int p = 0; p < view.plottableCount(); ++p)
      if (auto* c = dynamic_cast<CachedCurve*>(view.plottable(p))) all.push_back(c);
    return all;
  };
  auto pan = [&view](int i) { view.xAxis->moveRange((i % 2 ? 1 : -1) * view.xAxis->range().size() / 900); };
  auto zoom = [&view](int i) { view.xAxis->scaleRange(i % 2 ? 1.0 / 1.02 : 1.02); };
  view.replot(QCustomPlot::rpImmediateRefresh);  // fill the caches
  const ReplotTimes tick = median_replot(view, 15, [](int) {});
  const ReplotTimes pan_t = median_replot(view, 9, pan);
  const ReplotTimes zoom_t = median_replot(view, 9, zoom);
  view.setWholeMouseTracks(true);
  view.replot(QCustomPlot::rpImmediateRefresh);
  const ReplotTimes whole_tick = median_replot(view, 9, [](int) {});
  const ReplotTimes whole_pan = median_replot(view, 5, pan);
  for (auto* c : curves()) c->setCaching(false);
  const ReplotTimes whole_uncached = median_replot(view, 5, [](int) {});
  view.setWholeMouseTracks(false);
  const ReplotTimes recent_uncached = median_replot(view, 5, [](int) {});
  std::printf("PathView, as shown (mouse tracks: last 2 min, cached images):\n");
  print_row("tick (range unchanged)", tick);
  print_row("pan by 1 px (every curve stroked again)", pan_t);
  print_row("zoom by 2 %", zoom_t);
  std::printf("PathView, whole mouse tracks (View menu):\n");
  print_row("tick (range unchanged)", whole_tick);
  print_row("pan by 1 px", whole_pan);
  std::printf("without the image cache (every replot strokes everything):\n");
  print_row("whole mouse tracks (session 1's view)", whole_uncached);
  print_row("mouse tracks of the last 2 min", recent_uncached);
  const double decimated_ms = tick.wall_ms;
  view.setWholeMouseTracks(true);

  // Every point of every curve: the same view, its curves refilled in full.
  std::size_t full_points = 0;
  auto sensor = [&](std::size_t m, std::size_t i, double& x, double& y) {
    const double phi = batch_phi(xs, ys, i);
    const double c = std::cos(phi), s = std::sin(phi);
    x = xs[i] + c * four[m].position_m.x - s * four[m].position_m.y;
    y = ys[i] + s * four[m].position_m.x + c * four[m].position_m.y;
  };
  for (int p = 0; p < view.plottableCount(); ++p) {
    auto* curve = qobject_cast<QCPCurve*>(view.plottable(p));
    if (!curve) continue;
    const QString name = curve->name();
    QVector<double> cx, cy;
    if (curve == view.estimatedCurve()) {
      cx = QVector<double>(xs.begin(), xs.end());
      cy = QVector<double>(ys.begin(), ys.end());
    } else if (name.startsWith(QStringLiteral("true path"))) {
      for (const auto& t : truth) {
        cx.append(t.pose.x_m);
        cy.append(t.pose.y_m);
      }
    } else if (name.startsWith(QStringLiteral("mouse "))) {
      const std::size_t m = std::size_t(name.mid(6, 1).toInt() - 1);
      cx.resize(qsizetype(kPoints));
      cy.resize(qsizetype(kPoints));
      for (std::size_t i = 0; i < kPoints; ++i) sensor(m, i, cx[qsizetype(i)], cy[qsizetype(i)]);
    } else {
      continue;  // the robot's outline
    }
    if (auto* cached = dynamic_cast<CachedCurve*>(curve)) cached->setCaching(false);
    curve->setData(cx, cy);
    full_points += std::size_t(cx.size());
  }
  std::printf("all points: %zu in the view's curves (whole mouse tracks, no cache)\n", full_points);
  const ReplotTimes full = median_replot(view, 3, [](int) {});
  print_row("all points", full);
  std::printf("PathView replotTime as shown, tick: %.1f ms (target <= 16 ms: %s); pan %.1f ms, zoom %.1f ms (%s)"
              " — CPU pan %.1f ms, zoom %.1f ms (%s)\n",
              decimated_ms, decimated_ms <= 16.0 ? "met" : "MISSED", pan_t.wall_ms, zoom_t.wall_ms,
              std::max(pan_t.wall_ms, zoom_t.wall_ms) <= 16.0 ? "met" : "MISSED", pan_t.cpu_ms, zoom_t.cpu_ms,
              std::max(pan_t.cpu_ms, zoom_t.cpu_ms) <= 16.0 ? "met" : "MISSED");
  std::printf("ratio all points / as shown: tick %.0fx, pan %.1fx\n", full.wall_ms / decimated_ms, full.wall_ms / pan_t.wall_ms);
  // A tick only blits: the honest figure is a replot that strokes the whole view (pan / zoom).
  return std::max(pan_t.wall_ms, zoom_t.wall_ms) <= 16.0;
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
  // What the view strokes: the same level through CachedCurve::show (its
  // sleeve: <= 0.5 px deviation), drawn plainly (no image cache).
  QCustomPlot* shown = make_plot(1.1, 0.9);
  auto* shown_curve = new CachedCurve(shown->xAxis, shown->yAxis);
  shown_curve->setCaching(false);
  shown_curve->setPen(QPen(QColor(20, 70, 190), PathDecimator::kLongPathPenPx));
  shown_curve->setAntialiased(false);
  QElapsedTimer feed;
  feed.start();
  shown_curve->show(decimator, m_per_px, PathDecimator::kDrawTolerancePx);
  const double feed_ms = feed.nsecsElapsed() * 1e-6;
  const double shown_ms = median_replot_ms(*shown);
  std::printf("append to PathDecimator: %.1f ns per point\n", append_ns);
  std::printf("replotTime, all %zu points: %.1f ms\n", kPoints, full_ms);
  std::printf("replotTime, decimated:      %.1f ms (target <= 16 ms: %s)\n", decimated_ms,
              decimated_ms <= 16.0 ? "met" : "MISSED");
  std::printf("replotTime, decimated, 2 px pen: %.1f ms\n", wide_ms);
  std::printf("ratio all/decimated: %.1fx\n", full_ms / decimated_ms);
  std::printf("as the view strokes it (level + sleeve): %zu of %zu level points (fed in %.1f ms), replotTime %.1f ms "
              "(target <= 16 ms: %s); ratio all / shown %.1fx\n",
              shown_curve->shownPoints(), shown_curve->levelPoints(), feed_ms, shown_ms, shown_ms <= 16.0 ? "met" : "MISSED",
              full_ms / shown_ms);
  delete full;
  delete decimated;
  delete shown;
  const bool whole_ok = bench_whole_view(xs, ys);
  return shown_ms <= 16.0 && whole_ok ? 0 : 1;
}
