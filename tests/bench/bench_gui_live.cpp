// SPDX-License-Identifier: MIT
// Live-like throughput of the desktop application: 4 mice × 1 kHz through
// the acquisition thread and the step buffer into the GUI thread, with the
// whole window (path view, mice table, residual and twist plots) on screen.
//
// The source is a stand-in for LiveSource: the simulator's frames (4 mice at
// 1 kHz, arcs) handed out paced to the wall clock and stamped on
// CLOCK_MONOTONIC, read() blocking up to 1 ms when nothing is due — real time
// for the window (no pacing by the worker, estimator advanced on the clock).
// Measured, for kRunS seconds of wall time:
//  - frames handed out vs frames the estimator consumed (TrackingSession::
//    framesRead(): every frame the worker pushed; target: equal, none dropped);
//  - GUI-thread time per drain tick (drain + every view's refresh, without
//    the replot itself), median / p99 / max (the 33 ms tick's budget);
//  - replots per second of each plot (target <= 30) and their replotTime.
#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <thread>
#include <vector>

#include <qcustomplot.h>

#include "main_window.hpp"
#include "model/source_opening.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/simulator.hpp"
#include "tracking_session.hpp"
#include "views/path_view.hpp"
#include "views/residual_plot.hpp"
#include "views/twist_plot.hpp"

using namespace odomice;
using namespace odomice::ui;

namespace {

constexpr double kRunS = 20.0;

std::int64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}

SimulatedRobot four_mice_1khz() {
  SimulatedRobot robot = default_simulated_robot();
  robot.mice.resize(std::min<std::size_t>(robot.mice.size(), 4));
  for (auto& m : robot.mice) m.poll_hz = 1000.0;
  return robot;
}

class PacedLiveSource final : public Source {
 public:
  explicit PacedLiveSource(const SimulatedRobot& robot) {
    SimulationOptions o;
    o.duration_s = kRunS + 5.0;
    inner_ = make_simulator(robot, o);
  }
  std::vector<DeviceInfo> devices() const override { return inner_->devices(); }
  std::string description() const override { return "paced simulator (4 mice at 1 kHz)"; }
  bool at_end() const override { return ended_; }
  std::uint64_t handed_out() const { return handed_out_; }

  Result<std::size_t> read(std::span<Frame> out) override {
    if (start_wall_us_ < 0) start_wall_us_ = monotonic_us();
    const std::int64_t deadline = monotonic_us() + 1000;  // poll timeout 1 ms
    for (;;) {
      const std::int64_t now = monotonic_us();
      const std::int64_t elapsed = now - start_wall_us_;
      if (elapsed >= std::int64_t(kRunS * 1e6)) {
        ended_ = true;  // "unplugged": the stream ends here
        return std::size_t{0};
      }
      if (!fill()) return std::size_t{0};
      std::size_t n = 0;
      while (n < out.size() && !pending_.empty() && pending_.front().t_us - sim_first_us_ <= elapsed) {
        Frame f = pending_.front();
        pending_.pop_front();
        f.t_us = f.t_us - sim_first_us_ + start_wall_us_;  // kernel stamps: CLOCK_MONOTONIC
        out[n++] = f;
      }
      if (n > 0) {
        handed_out_ += n;
        return n;
      }
      if (now >= deadline) return std::size_t{0};
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }

 private:
  bool fill() {
    if (pending_.size() > 256) return true;
    std::vector<Frame> buf(4096);
    auto n = inner_->read(buf);
    if (!n || *n == 0) return !pending_.empty();
    if (sim_first_us_ < 0) sim_first_us_ = buf[0].t_us;
    pending_.insert(pending_.end(), buf.begin(), buf.begin() + long(*n));
    return true;
  }

  std::unique_ptr<Source> inner_;
  std::deque<Frame> pending_;
  std::int64_t sim_first_us_ = -1, start_wall_us_ = -1;
  std::uint64_t handed_out_ = 0;
  bool ended_ = false;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  const SimulatedRobot robot = four_mice_1khz();
  const Calibration calibration = calibration_of(robot);

  TrackingSession session;
  MainWindow window(&session);
  window.resize(1380, 860);
  window.show();

  auto source = std::make_unique<PacedLiveSource>(robot);
  PacedLiveSource* paced = source.get();
  OpenedSource opened;
  opened.mice = calibration.mice;
  auto map = match_devices(calibration, source->devices());
  if (!map) return 2;
  opened.device_to_mouse = *map;
  opened.source = std::move(source);
  opened.description = "paced simulator (4 mice at 1 kHz)";
  opened.calibration_label = "true mice";
  opened.real_time = true;
  opened.live_counters = [] { return LiveCounters{}; };
  SourceSpec spec;
  spec.kind = SourceKind::live;

  // The session's own 33 ms timer drains; measure each drain (and the views'
  // refresh it triggers through updated()) on the GUI thread.
  std::vector<double> drain_ms;
  QElapsedTimer tick;
  QObject::connect(&session, &TrackingSession::updated, &session, [&] { drain_ms.push_back(tick.nsecsElapsed() * 1e-6); });
  // Start timing at each timer tick: a zero-interval hook before the drain
  // is not available, so time drain() explicitly instead of the timer's.
  session.setRefreshInterval(1 << 30);
  QTimer ticker;
  ticker.setInterval(TrackingSession::kRefreshMs);
  ticker.setTimerType(Qt::PreciseTimer);  // as the session's own timer would tick on an idle machine
  QObject::connect(&ticker, &QTimer::timeout, &session, [&] {
    tick.start();
    session.drain();
  });

  struct PlotCount {
    const char* name;
    QCustomPlot* plot;
    int replots = 0;         // after the first second (window shown, first fit)
    std::vector<double> ms;
  };
  std::vector<PlotCount> plots{{"path view", window.pathView(), 0, {}},
                               {"residual plot", window.residualPlot(), 0, {}},
                               {"twist plot", window.twistPlot(), 0, {}}};
  QElapsedTimer wall;
  for (auto& p : plots)
    QObject::connect(p.plot, &QCustomPlot::afterReplot, p.plot, [&p, &wall] {
      if (wall.isValid() && wall.elapsed() >= 1000) ++p.replots;
      p.ms.push_back(p.plot->replotTime(false));
    });

  bool finished = false;
  QObject::connect(&session, &TrackingSession::finished, &app, [&] { finished = true; });
  session.open(std::move(opened), spec);
  session.setRefreshInterval(1 << 30);  // open() started the session's timer: ours drains
  ticker.start();
  wall.start();
  while (!finished && wall.elapsed() < qint64((kRunS + 30.0) * 1000)) QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  ticker.stop();
  const double run_s = wall.nsecsElapsed() * 1e-9;
  session.drain();

  const std::uint64_t in = paced->handed_out();
  const std::uint64_t consumed = session.framesRead();
  std::printf("4 mice x 1 kHz for %.1f s of wall time (run took %.1f s)\n", kRunS, run_s);
  std::printf("frames handed out by the source: %llu (%.0f per s)\n", (unsigned long long)in, double(in) / kRunS);
  std::printf("frames consumed by the estimator: %llu  (dropped: %lld, target 0: %s)\n", (unsigned long long)consumed,
              (long long)in - (long long)consumed, in == consumed ? "met" : "MISSED");
  std::printf("steps drawn: %zu\n", session.history().size());
  std::printf("GUI thread per drain tick (drain + views' refresh): median %.2f ms, p99 %.2f ms, max %.2f ms over %zu ticks\n",
              percentile(drain_ms, 0.5), percentile(drain_ms, 0.99), percentile(drain_ms, 1.0), drain_ms.size());
  bool replots_ok = true;
  for (auto& p : plots) {
    const double per_s = p.replots / (run_s - 1.0);
    replots_ok = replots_ok && per_s <= 30.0;
    std::printf("%-13s replots: %.1f per s (target <= 30: %s), replotTime median %.2f ms, max %.2f ms\n", p.name, per_s,
                per_s <= 30.0 ? "met" : "MISSED", percentile(p.ms, 0.5), percentile(p.ms, 1.0));
  }
  double busy_ms = 0;
  for (double d : drain_ms) busy_ms += d;
  for (auto& p : plots)
    for (double d : p.ms) busy_ms += d;
  std::printf("GUI thread busy (drains + replots): %.1f %% of wall time\n", 100.0 * busy_ms / (run_s * 1e3));
  session.close();
  return in == consumed && replots_ok ? 0 : 1;
}
