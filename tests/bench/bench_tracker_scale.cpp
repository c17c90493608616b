// SPDX-License-Identifier: MIT
// Scale of the one tracking run (odomice/tracker.hpp): can a live Tracker
// keep up with 8 gaming mice polling at 8 kHz (64,000 reports/s)?
//
// The source plays the kernel in process, so what is measured is the
// Tracker and its TrackingRun, not a test bed: a paced generator whose
// read() returns every report due by now (stamped with its due time on
// CLOCK_MONOTONIC, as EVIOCSCLOCKID stamps), sleeping until the next one
// when none is due. Each round the consumer — a TrackingRun in live mode,
// as `odomice track` and the Odometer run it — pushes the reports and then
// takes Estimator::provisional_pose() (what a robot's controller reads).
// Per report:
//   prov_us:  read() returned it → the provisional pose including it;
//   late_us:  its stamp → the provisional pose including it (adds how far
//             the consumer fell behind: grows without bound if it cannot
//             keep up).
// CPU: the consumer thread's CPU time over the wall time, in % of one core,
// without the time inside the generator's read() (the kernel's work); the
// baseline in the same run is the generator read without a Tracker.
// Targets (issue 13): 0 reports lost, prov p99 <= 1 ms, < 20 % of one core
// for the Tracker. Then the 4 mice × 1 kHz stream of bench_live_latency in
// process, through the Estimator directly (the loop before the Tracker)
// and through a Tracker: the ratio says what the Tracker costs.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "odomice/tracking_run.hpp"

using namespace odomice;

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

std::int64_t now_ns(clockid_t clock = CLOCK_MONOTONIC) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

void sleep_until_ns(std::int64_t t_ns) {
  timespec ts{static_cast<time_t>(t_ns / 1'000'000'000), static_cast<long>(t_ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// `mice` mice on a circle of 0.1 m, noses forward, 40,000 counts/m.
std::vector<MouseModel> mice_on_circle(int mice) {
  std::vector<MouseModel> models(static_cast<std::size_t>(mice));
  for (int i = 0; i < mice; ++i) {
    const double a = 2.0 * M_PI * i / mice;
    models[std::size_t(i)].position_m = {0.1 * std::cos(a), 0.1 * std::sin(a)};
    models[std::size_t(i)].counts_per_m = {40000.0, 40000.0};
  }
  return models;
}

// The kernel, in process: mouse k % mice reports at slot k, every
// 1 / (mice × rate_hz), out of phase; dy = -4 per report (at 8 kHz: 0.8 m/s
// straight ahead).
class PacedGenerator final : public Source {
 public:
  PacedGenerator(int mice, double rate_hz, double duration_s)
      : mice_(mice), slot_ns_(1e9 / (mice * rate_hz)),
        total_(static_cast<std::uint64_t>(std::llround(duration_s * mice * rate_hz))),
        start_ns_(now_ns() + 20'000'000) {}

  std::vector<DeviceInfo> devices() const override {
    std::vector<DeviceInfo> d(static_cast<std::size_t>(mice_));
    for (int i = 0; i < mice_; ++i) d[std::size_t(i)].port = "usb-bench-" + std::to_string(i + 1);
    return d;
  }
  Result<std::size_t> read(std::span<Frame> out) override {
    const std::int64_t cpu0 = now_ns(CLOCK_THREAD_CPUTIME_ID);
    const auto n = generate(out);
    cpu_ns_ += now_ns(CLOCK_THREAD_CPUTIME_ID) - cpu0;
    return n;
  }
  // CPU time of this thread spent inside read() (the kernel's share).
  std::int64_t cpu_ns() const { return cpu_ns_; }

  std::size_t generate(std::span<Frame> out) {
    if (next_ >= total_) return 0;
    std::int64_t now = now_ns();
    if (due_ns(next_) > now) {  // nothing due: wait for the next report, as poll() would
      sleep_until_ns(due_ns(next_));
      now = now_ns();
    }
    std::size_t n = 0;
    while (n < out.size() && next_ < total_ && due_ns(next_) <= now) {
      out[n++] = Frame{due_ns(next_) / 1000, static_cast<DeviceIndex>(next_ % std::uint64_t(mice_)),
                       FrameKind::motion, 0, -4};
      ++next_;
    }
    returned_ns_ = now_ns();
    return n;
  }
  // When the last read() returned (CLOCK_MONOTONIC ns).
  std::int64_t returned_ns() const { return returned_ns_; }
  bool at_end() const override { return next_ >= total_; }
  std::string description() const override { return "paced generator"; }
  std::uint64_t total() const { return total_; }

 private:
  std::int64_t due_ns(std::uint64_t k) const { return start_ns_ + std::int64_t(double(k) * slot_ns_); }

  int mice_;
  double slot_ns_;
  std::uint64_t total_;
  std::int64_t start_ns_;
  std::uint64_t next_ = 0;
  std::int64_t returned_ns_ = 0;
  std::int64_t cpu_ns_ = 0;
};

struct Counter final : StepSink {
  std::uint64_t frames = 0, steps = 0;
  std::vector<std::int64_t> round_stamps_us;  // the stamps pushed since cleared
  void on_frame(const Frame& f) override {
    ++frames;
    round_stamps_us.push_back(f.t_us);
  }
  void on_step(const Step& s) override {
    ++steps;
    benchmark::DoNotOptimize(s.pose);
  }
};

struct ScaleResult {
  std::vector<double> prov_us, late_us;
  std::uint64_t generated = 0, tracked = 0, steps = 0;
  double wall_s = 0, cpu_s = 0;
  double generator_cpu_s = 0;  // of cpu_s, inside the generator's read()
};

// `with_tracker` false: the generator read alone (the baseline's CPU).
ScaleResult run_scale(int mice, double rate_hz, double duration_s, bool with_tracker) {
  ScaleResult r;
  PacedGenerator source(mice, rate_hz, duration_s);
  std::vector<int> map(static_cast<std::size_t>(mice));
  for (int i = 0; i < mice; ++i) map[std::size_t(i)] = i;
  TrackerOptions options;
  options.live = true;
  Tracker tracker(mice_on_circle(mice), map, options);
  Counter counter;
  tracker.add_sink(counter);
  r.prov_us.reserve(source.total());
  r.late_us.reserve(source.total());
  std::vector<Frame> frames(4096);
  const std::int64_t wall0 = now_ns(), cpu0 = now_ns(CLOCK_THREAD_CPUTIME_ID);
  if (with_tracker) {
    TrackingRun run(source, tracker);
    for (;;) {
      counter.round_stamps_us.clear();
      auto round = run.round();
      if (!round || round->ended) break;
      const TimedPose p = tracker.provisional_pose();
      benchmark::DoNotOptimize(p);
      const std::int64_t prov_done = now_ns();
      const double prov_us = double(prov_done - source.returned_ns()) / 1e3;
      for (std::int64_t stamp_us : counter.round_stamps_us) {
        r.prov_us.push_back(prov_us);
        r.late_us.push_back(double(prov_done) / 1e3 - double(stamp_us));
      }
    }
  } else {
    for (;;) {
      auto n = source.read(frames);
      if (!n || *n == 0) break;
      r.tracked += *n;
    }
  }
  r.wall_s = double(now_ns() - wall0) * 1e-9;
  r.cpu_s = double(now_ns(CLOCK_THREAD_CPUTIME_ID) - cpu0) * 1e-9;
  r.generator_cpu_s = double(source.cpu_ns()) * 1e-9;
  r.generated = source.total();
  if (with_tracker) {
    r.tracked = counter.frames;
    r.steps = counter.steps;
  }
  return r;
}

ScaleResult g_scale, g_scale_baseline;

void BM_tracker_8_mice_8khz(benchmark::State& state) {
  for (auto _ : state) {
    g_scale_baseline = run_scale(8, 8000.0, 3.0, false);
    g_scale = run_scale(8, 8000.0, 3.0, true);
  }
  state.counters["lost"] = double(g_scale.generated - g_scale.tracked);
  state.counters["prov_p99_us"] = percentile(g_scale.prov_us, 0.99);
  state.counters["late_p99_us"] = percentile(g_scale.late_us, 0.99);
  state.counters["tracker_cpu_pct"] = 100.0 * (g_scale.cpu_s - g_scale.generator_cpu_s) / g_scale.wall_s;
  state.counters["baseline_cpu_pct"] =
      100.0 * (g_scale_baseline.cpu_s - g_scale_baseline.generator_cpu_s) / g_scale_baseline.wall_s;
}

// 4 mice × 1 kHz in memory, one frame per 250 µs slot (bench_live_latency's
// stream), each frame pushed and its provisional pose taken: the Estimator
// directly (before) and a Tracker (after), in the same run.
struct PerFrame {
  std::vector<double> push_ns, prov_ns;
};

template <class Push, class Provisional>
PerFrame per_frame(Push&& push, Provisional&& provisional) {
  PerFrame r;
  constexpr int kMice = 4, kReports = 3000;
  for (int k = 0; k < kReports * kMice; ++k) {
    const Frame f{1'000'000 + k * 250, static_cast<DeviceIndex>(k % kMice), FrameKind::motion, 0, -4};
    const std::int64_t t0 = now_ns();
    push(f);
    const std::int64_t t1 = now_ns();
    const TimedPose p = provisional();
    benchmark::DoNotOptimize(p);
    const std::int64_t t2 = now_ns();
    r.push_ns.push_back(double(t1 - t0));
    r.prov_ns.push_back(double(t2 - t0));
  }
  return r;
}

PerFrame g_before, g_after;

void BM_4_mice_1khz_estimator_direct(benchmark::State& state) {
  for (auto _ : state) {
    Estimator estimator(mice_on_circle(4), {0, 1, 2, 3});
    const StepCallback on_step = [](const Step& s) { benchmark::DoNotOptimize(s.pose); };
    g_before = per_frame([&](const Frame& f) { estimator.push(f, on_step); },
                         [&] { return estimator.provisional_pose(); });
  }
  state.counters["prov_p50_ns"] = percentile(g_before.prov_ns, 0.5);
  state.counters["prov_p99_ns"] = percentile(g_before.prov_ns, 0.99);
}

void BM_4_mice_1khz_tracker(benchmark::State& state) {
  for (auto _ : state) {
    Tracker tracker(mice_on_circle(4), {0, 1, 2, 3});
    Counter counter;
    tracker.add_sink(counter);
    g_after = per_frame([&](const Frame& f) { tracker.push(f); }, [&] { return tracker.provisional_pose(); });
  }
  state.counters["prov_p50_ns"] = percentile(g_after.prov_ns, 0.5);
  state.counters["prov_p99_ns"] = percentile(g_after.prov_ns, 0.99);
}

BENCHMARK(BM_4_mice_1khz_estimator_direct)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_4_mice_1khz_tracker)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_tracker_8_mice_8khz)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const ScaleResult& s = g_scale;
  const double cpu = 100.0 * (s.cpu_s - s.generator_cpu_s) / s.wall_s;
  const double gen_cpu = 100.0 * s.generator_cpu_s / s.wall_s;
  const double base_cpu =
      100.0 * (g_scale_baseline.cpu_s - g_scale_baseline.generator_cpu_s) / g_scale_baseline.wall_s;
  const std::uint64_t lost = s.generated - s.tracked;
  const double prov_p99 = percentile(s.prov_us, 0.99);
  std::printf("8 mice x 8 kHz live Tracker, 3 s (%llu reports, %llu steps): lost %llu; read()->provisional pose "
              "p50 %.1f us p99 %.1f us; stamp->provisional pose p50 %.1f us p99 %.1f us; the consumer outside "
              "read(): %.1f %% of one core (read-only baseline %.1f %%; the generator inside read() %.1f %%)\n",
              static_cast<unsigned long long>(s.generated), static_cast<unsigned long long>(s.steps),
              static_cast<unsigned long long>(lost), percentile(s.prov_us, 0.5), prov_p99,
              percentile(s.late_us, 0.5), percentile(s.late_us, 0.99), cpu, base_cpu, gen_cpu);
  std::printf("target 0 lost, read()->provisional p99 <= 1000 us, Tracker < 20 %% of one core: %s\n",
              (lost == 0 && prov_p99 <= 1000.0 && cpu < 20.0) ? "met" : "MISSED");
  const double before = percentile(g_before.prov_ns, 0.99), after = percentile(g_after.prov_ns, 0.99);
  std::printf("4 mice x 1 kHz per frame push()+provisional_pose(): Estimator directly p50 %.0f ns p99 %.0f ns; "
              "Tracker p50 %.0f ns p99 %.0f ns; ratio Tracker/Estimator p50 %.2f p99 %.2f\n",
              percentile(g_before.prov_ns, 0.5), before, percentile(g_after.prov_ns, 0.5), after,
              percentile(g_after.prov_ns, 0.5) / percentile(g_before.prov_ns, 0.5), after / before);
  return 0;
}
