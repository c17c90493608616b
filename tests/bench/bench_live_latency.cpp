// SPDX-License-Identifier: MIT
// Live-path latency with 4 fake umockdev mice at 1 kHz (run under
// umockdev-wrapper). A writer thread plays the kernel: every 250 µs one of
// the mice (round robin, so each reports at 1 kHz, out of phase) queues a
// motion report stamped with CLOCK_MONOTONIC now — the stamp a kernel with
// EVIOCSCLOCKID(CLOCK_MONOTONIC) would put on it. The consumer reads
// LiveSource and pushes every frame into the Estimator, as `odomice track`
// does. Measured per frame, all on CLOCK_MONOTONIC in this process:
//   consumer_us: read() returned the frame → Estimator::push() returned
//                (the frame's counts are in the estimator's pose state);
//   e2e_us:      the frame was queued in the fake node → push() returned
//                (adds the pty, the reader thread and the queue hand-off);
//   pose_us:     read() returned the frame → the step that contains it was
//                handed to the callback (the pose including the frame is
//                available); bounded below by the wait for the step's end and
//                the estimator's time alignment, so it depends on period_ms;
//   step_us:     a step's end time → its pose handed to the callback;
//   prov_us:     read() returned the frame → Estimator::provisional_pose()
//                returned the pose that includes it (push + provisional).
// Baseline in the same run: the same stream read without the estimator.
// Target (issue 4): frame leaving read() → its pose available, p99 <= 1 ms,
// no frame lost: met by the provisional pose (prov_us); the time-aligned
// step pose (pose_us) waits for the step's end and every mouse's next
// report by design.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "fake_testbed.hpp"
#include "odomice/estimator.hpp"
#include "odomice/live_source.hpp"
#include "odomice/tracking_run.hpp"

using namespace odomice;
using namespace odomice::test;

namespace {

// The core's and the test bed's: both CLOCK_MONOTONIC in µs.
using odomice::monotonic_now_us;

constexpr int kMice = 4;
constexpr int kReportsPerMouse = 3000;  // 3 s at 1 kHz
constexpr std::int64_t kSlotUs = 250;   // one mouse every 250 µs

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

void sleep_until_us(std::int64_t t_us) {
  timespec ts{static_cast<time_t>(t_us / 1'000'000), static_cast<long>((t_us % 1'000'000) * 1000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

struct RunResult {
  std::vector<double> consumer_us, e2e_us, pose_us, step_us, prov_us;
  std::uint64_t injected = 0, received = 0, overflowed = 0, late = 0;
  bool ok = true;
};

// `count` fake USB mice in `bed` (ports usb-0000:00:14.0-1..) and the live
// source reading them; nullptr (the reason on stderr) when the bed fails,
// e.g. outside umockdev-wrapper.
std::unique_ptr<LiveSource> open_fake_mice(FakeTestbed& bed, int count, const std::string& name,
                                           std::vector<FakeDevice>& mice) {
  std::vector<std::string> nodes;
  for (int i = 0; i < count; ++i) {
    FakeDevice d;
    d.event_number = 20 + i;
    d.input_number = 40 + i;
    d.name = name + " " + std::to_string(i);
    d.phys = "usb-0000:00:14.0-" + std::to_string(i + 1) + "/input0";
    if (!bed.add(d)) {
      std::fprintf(stderr, "bench: %s\n", bed.error().c_str());
      return nullptr;
    }
    mice.push_back(d);
    nodes.push_back(d.node());
  }
  auto source = LiveSource::open(nodes);
  if (!source) {
    std::fprintf(stderr, "bench: %s\n", source.error().message.c_str());
    return nullptr;
  }
  return std::move(*source);
}

RunResult run_once(bool with_estimator, double period_s = kDefaultPeriodS) {
  RunResult r;
  FakeTestbed bed;
  std::vector<FakeDevice> mice;
  const auto source = open_fake_mice(bed, kMice, "Bench Mouse", mice);
  if (!source) {
    r.ok = false;
    return r;
  }

  // Four mice on a square, 0.1 m from the centre, all noses forward.
  std::vector<MouseModel> models(kMice);
  const double pos[4][2] = {{0.1, 0.1}, {0.1, -0.1}, {-0.1, -0.1}, {-0.1, 0.1}};
  for (int i = 0; i < kMice; ++i) {
    models[i].position_m = {pos[i][0], pos[i][1]};
    models[i].counts_per_m = {40000.0, 40000.0};
  }
  EstimatorOptions options;
  options.period_s = period_s;
  Estimator estimator(models, {0, 1, 2, 3}, options);
  struct Waiting {
    std::int64_t t_us, read_us;
  };
  std::vector<Waiting> waiting;  // frames pushed whose step is not out yet (FIFO)
  std::size_t waiting_head = 0;

  std::atomic<bool> writer_failed{false};
  const std::int64_t start_us = monotonic_now_us() + 20'000;
  std::thread writer([&] {
    for (int k = 0; k < kReportsPerMouse * kMice; ++k) {
      sleep_until_us(start_us + k * kSlotUs);
      // dy < 0: the sensor moves forward (docs/design.md#frames-and-conventions):
      // the robot drives straight.
      if (!bed.write_motion(mice[k % kMice], monotonic_now_us(), 0, -4)) writer_failed = true;
    }
  });
  r.injected = std::uint64_t{kReportsPerMouse} * kMice;

  const StepCallback on_step = [&](const Step& step) {
    const std::int64_t now = monotonic_now_us();
    r.step_us.push_back(static_cast<double>(now) - step.t_s * 1e6);
    const double end_us = step.t_s * 1e6;
    while (waiting_head < waiting.size() && static_cast<double>(waiting[waiting_head].t_us) <= end_us + 0.5) {
      r.pose_us.push_back(static_cast<double>(now - waiting[waiting_head].read_us));
      ++waiting_head;
    }
  };
  std::vector<Frame> frames(256);
  const std::int64_t deadline_us = start_us + kReportsPerMouse * 1000 + 2'000'000;
  while (r.received < r.injected && monotonic_now_us() < deadline_us) {
    auto n = source->read(frames);
    if (!n) break;
    const std::int64_t read_us = monotonic_now_us();
    for (std::size_t i = 0; i < *n; ++i) {
      const Frame& f = frames[i];
      if (f.kind != FrameKind::motion) continue;
      if (with_estimator) {
        waiting.push_back(Waiting{f.t_us, read_us});
        estimator.push(f, on_step);
      }
      const std::int64_t done_us = monotonic_now_us();
      if (with_estimator) {
        const TimedPose p = estimator.provisional_pose();
        benchmark::DoNotOptimize(p);
        r.prov_us.push_back(static_cast<double>(monotonic_now_us() - read_us));
      }
      r.consumer_us.push_back(static_cast<double>(done_us - read_us));
      r.e2e_us.push_back(static_cast<double>(done_us - f.t_us));
      ++r.received;
    }
  }
  writer.join();
  r.overflowed = source->overflowed_frames();
  r.late = source->late_frames();
  r.ok = !writer_failed;
  return r;
}

RunResult g_baseline, g_estimator, g_estimator_1ms;

void report(benchmark::State& state, const RunResult& r) {
  state.counters["e2e_p50_us"] = percentile(r.e2e_us, 0.50);
  state.counters["e2e_p99_us"] = percentile(r.e2e_us, 0.99);
  state.counters["consumer_p50_us"] = percentile(r.consumer_us, 0.50);
  state.counters["consumer_p99_us"] = percentile(r.consumer_us, 0.99);
  state.counters["lost"] = static_cast<double>(r.injected - r.received);
  state.counters["late"] = static_cast<double>(r.late);
  if (!r.step_us.empty()) {
    state.counters["pose_p50_us"] = percentile(r.pose_us, 0.50);
    state.counters["pose_p99_us"] = percentile(r.pose_us, 0.99);
    state.counters["step_p50_us"] = percentile(r.step_us, 0.50);
    state.counters["step_p99_us"] = percentile(r.step_us, 0.99);
    state.counters["prov_p50_us"] = percentile(r.prov_us, 0.50);
    state.counters["prov_p99_us"] = percentile(r.prov_us, 0.99);
  }
}

void BM_live_read_only(benchmark::State& state) {
  for (auto _ : state) g_baseline = run_once(false);
  if (!g_baseline.ok) state.SkipWithError("fake mice failed (run under umockdev-wrapper)");
  report(state, g_baseline);
}

void BM_live_read_estimator(benchmark::State& state) {
  for (auto _ : state) g_estimator = run_once(true);
  if (!g_estimator.ok) state.SkipWithError("fake mice failed (run under umockdev-wrapper)");
  report(state, g_estimator);
}

void BM_live_read_estimator_1ms(benchmark::State& state) {
  for (auto _ : state) g_estimator_1ms = run_once(true, kMinPeriodS);
  if (!g_estimator_1ms.ok) state.SkipWithError("fake mice failed (run under umockdev-wrapper)");
  report(state, g_estimator_1ms);
}

// Without umockdev (which can stall on a loaded machine): the same 4 mice ×
// 1 kHz stream made in memory, one frame per 250 µs slot, each pushed and
// then its provisional pose taken; per-frame wall time of push() alone
// (baseline) and of push() + provisional_pose(), 10 ms steps. The cost of
// the consumer's side only: add read()'s hand-off from the live runs.
void BM_in_process_provisional(benchmark::State& state) {
  std::vector<MouseModel> models(kMice);
  const double pos[4][2] = {{0.1, 0.1}, {0.1, -0.1}, {-0.1, -0.1}, {-0.1, 0.1}};
  for (int i = 0; i < kMice; ++i) {
    models[i].position_m = {pos[i][0], pos[i][1]};
    models[i].counts_per_m = {40000.0, 40000.0};
  }
  auto now_ns = [] {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
  };
  std::vector<double> push_ns, prov_ns;
  for (auto _ : state) {
    Estimator estimator(models, {0, 1, 2, 3});
    const StepCallback on_step = [](const Step& st) { benchmark::DoNotOptimize(st.pose); };
    for (int k = 0; k < kReportsPerMouse * kMice; ++k) {
      const Frame f{1'000'000 + k * kSlotUs, static_cast<DeviceIndex>(k % kMice), FrameKind::motion, 0, -4};
      const std::int64_t t0 = now_ns();
      estimator.push(f, on_step);
      const std::int64_t t1 = now_ns();
      const TimedPose p = estimator.provisional_pose();
      benchmark::DoNotOptimize(p);
      const std::int64_t t2 = now_ns();
      push_ns.push_back(static_cast<double>(t1 - t0));
      prov_ns.push_back(static_cast<double>(t2 - t0));
    }
  }
  state.counters["push_p50_ns"] = percentile(push_ns, 0.50);
  state.counters["push_p99_ns"] = percentile(push_ns, 0.99);
  state.counters["prov_p50_ns"] = percentile(prov_ns, 0.50);
  state.counters["prov_p99_ns"] = percentile(prov_ns, 0.99);
  std::printf("in process, 4 mice x 1 kHz, 10 ms steps: push() p50 %.0f ns p99 %.0f ns; push() + "
              "provisional_pose() p50 %.0f ns p99 %.0f ns\n",
              percentile(push_ns, 0.5), percentile(push_ns, 0.99), percentile(prov_ns, 0.5),
              percentile(prov_ns, 0.99));
}

// How far umockdev keeps up: `mice` fake mice reporting at `rate_hz` each
// (a writer thread plays the USB host: every 1/rate_hz one report per
// mouse, stamped now + i µs), read by a live Tracker through a TrackingRun
// as `odomice track` runs it; 2 s. Lost = reports written − reports the
// Tracker got. The writer stops after 2 s of wall time: when it wrote fewer
// reports than the rate asks, umockdev's pty is the limit, not the Tracker.
struct ScaleRow {
  int mice = 0;
  double rate_hz = 0;
  std::uint64_t written = 0, tracked = 0, overflowed = 0;
  double prov_p99_us = 0, writer_behind_ms = 0;
  bool ok = true;
};

ScaleRow live_tracker_scale(int mice, double rate_hz) {
  ScaleRow row{mice, rate_hz};
  FakeTestbed bed;
  std::vector<FakeDevice> devices;
  const auto source = open_fake_mice(bed, mice, "Scale Mouse", devices);
  if (!source) {
    row.ok = false;
    return row;
  }
  std::vector<MouseModel> models(static_cast<std::size_t>(mice));
  std::vector<int> map(static_cast<std::size_t>(mice));
  for (int i = 0; i < mice; ++i) {
    const double a = 2.0 * 3.141592653589793 * i / mice;
    models[std::size_t(i)].position_m = {0.1 * std::cos(a), 0.1 * std::sin(a)};
    models[std::size_t(i)].counts_per_m = {40000.0, 40000.0};
    map[std::size_t(i)] = i;
  }
  TrackerOptions options;
  options.live = true;
  Tracker tracker(models, map, options);
  struct Count final : StepSink {
    std::uint64_t motion = 0;
    std::int64_t first_pushed_us = -1;  // this round's first frame reached the Tracker
    void on_frame(const Frame& f) override {
      motion += f.kind == FrameKind::motion;
      if (first_pushed_us < 0) first_pushed_us = monotonic_now_us();
    }
    void on_step(const Step&) override {}
  } count;
  tracker.add_sink(count);

  const double tick_us = 1e6 / rate_hz;
  const int ticks = static_cast<int>(2.0 * rate_hz);
  std::atomic<bool> done{false};
  std::atomic<std::uint64_t> written{0};
  std::int64_t behind_us = 0;  // the writer's; read after join()
  const std::int64_t start_us = monotonic_now_us() + 20'000;
  std::thread writer([&] {
    for (int k = 0; k < ticks; ++k) {
      sleep_until_us(start_us + std::int64_t(k * tick_us));
      const std::int64_t now = monotonic_now_us();
      // Past 2 s of wall time the bed cannot keep this rate: stop writing.
      if (now > start_us + 2'000'000) break;
      behind_us = std::max(behind_us, now - (start_us + std::int64_t(k * tick_us)));
      for (int i = 0; i < mice; ++i)
        if (bed.write_motion(devices[std::size_t(i)], now + i, 0, -4)) ++written;
    }
    done = true;
  });
  TrackingRun run(*source, tracker);
  std::vector<double> prov_us;
  const std::int64_t deadline = start_us + 2'000'000 + 2'000'000;
  while (monotonic_now_us() < deadline && !(done && count.motion >= written)) {
    count.first_pushed_us = -1;
    if (!run.round()) break;
    if (count.first_pushed_us >= 0) {  // read() returned frames: they were pushed at once
      benchmark::DoNotOptimize(tracker.provisional_pose());
      prov_us.push_back(double(monotonic_now_us() - count.first_pushed_us));
    }
  }
  writer.join();
  row.written = written;
  row.tracked = count.motion;
  row.overflowed = source->overflowed_frames();
  row.prov_p99_us = percentile(prov_us, 0.99);
  row.writer_behind_ms = double(behind_us) * 1e-3;
  return row;
}

std::vector<ScaleRow> g_scale_rows;

void BM_live_tracker_scale(benchmark::State& state) {
  for (auto _ : state) g_scale_rows.push_back(live_tracker_scale(int(state.range(0)), double(state.range(1))));
  const ScaleRow& r = g_scale_rows.back();
  if (!r.ok) state.SkipWithError("fake mice failed (run under umockdev-wrapper)");
  state.counters["lost"] = double(r.written - std::min(r.written, r.tracked));
  state.counters["overflowed"] = double(r.overflowed);
  state.counters["prov_p99_us"] = r.prov_p99_us;
  state.counters["written_per_s"] = double(r.written) / 2.0;
  state.counters["writer_behind_ms"] = r.writer_behind_ms;
}

BENCHMARK(BM_in_process_provisional)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_live_read_only)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_live_read_estimator)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_live_read_estimator_1ms)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_live_tracker_scale)
    // 8 x 4 kHz and up hang the bed: the writer blocks in a fake node's pty
    // once more than 4095 bytes wait in it (umockdev then splits an
    // input_event, libevdev refuses the short read and that mouse is read no
    // more). In process, bench_tracker_scale holds 8 x 8 kHz.
    ->Args({4, 1000})->Args({8, 1000})->Args({8, 2000})
    ->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const RunResult& r = g_estimator;
  const auto lost = r.injected - r.received;
  const double consumer_p99 = percentile(r.consumer_us, 0.99);
  std::printf("live, %d mice x 1 kHz, %d s, period 10 ms: read()->push() p50 %.1f us p99 %.1f us "
              "(read-only baseline p99 %.1f us); fake-kernel stamp->push() p50 %.0f us p99 %.0f us "
              "(baseline p99 %.0f us); read()->pose of the frame p50 %.0f us p99 %.0f us; lost %llu; "
              "lifted for order %llu\n",
              kMice, kReportsPerMouse / 1000, percentile(r.consumer_us, 0.5), consumer_p99,
              percentile(g_baseline.consumer_us, 0.99), percentile(r.e2e_us, 0.5), percentile(r.e2e_us, 0.99),
              percentile(g_baseline.e2e_us, 0.99), percentile(r.pose_us, 0.5), percentile(r.pose_us, 0.99),
              static_cast<unsigned long long>(lost), static_cast<unsigned long long>(r.late));
  std::printf("period 1 ms: read()->pose of the frame p50 %.0f us p99 %.0f us; lost %llu\n",
              percentile(g_estimator_1ms.pose_us, 0.5), percentile(g_estimator_1ms.pose_us, 0.99),
              static_cast<unsigned long long>(g_estimator_1ms.injected - g_estimator_1ms.received));
  for (const ScaleRow& row : g_scale_rows)
    std::printf("umockdev, live Tracker: %d mice x %.0f Hz for 2 s: %llu of %.0f reports written, "
                "%llu tracked (lost %llu, queue overflow %llu); frames pushed -> provisional pose p99 %.0f us; "
                "writer behind its schedule by up to %.1f ms\n",
                row.mice, row.rate_hz, static_cast<unsigned long long>(row.written), 2.0 * row.mice * row.rate_hz,
                static_cast<unsigned long long>(row.tracked),
                static_cast<unsigned long long>(row.written - std::min(row.written, row.tracked)),
                static_cast<unsigned long long>(row.overflowed), row.prov_p99_us, row.writer_behind_ms);
  const double prov_p99 = percentile(r.prov_us, 0.99);
  std::printf("provisional pose (period 10 ms): read()->provisional_pose() p50 %.1f us p99 %.1f us; period 1 ms: "
              "p50 %.1f us p99 %.1f us (same run's read()->push() p99 %.1f us)\n",
              percentile(r.prov_us, 0.5), prov_p99, percentile(g_estimator_1ms.prov_us, 0.5),
              percentile(g_estimator_1ms.prov_us, 0.99), consumer_p99);
  std::printf("target read()->push() p99 <= 1000 us, no frame lost: %s\n",
              (consumer_p99 <= 1000.0 && lost == 0) ? "met" : "MISSED");
  std::printf("target read()->pose including the frame p99 <= 1000 us, no frame lost: provisional pose %s, "
              "time-aligned step pose %s\n",
              (prov_p99 <= 1000.0 && lost == 0) ? "met" : "MISSED",
              (percentile(r.pose_us, 0.99) <= 1000.0 && lost == 0) ? "met" : "MISSED");
  return 0;
}
