// End to end: 30 minutes of 4 mice at 1 kHz from the simulator, pre-generated
// into memory, pushed through Estimator (frames per second, target >= 2 M/s),
// peak memory (VmHWM); then the same frames written to a recording in /tmp
// and tracked from the file (reader + estimator).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "odomice/estimator.hpp"
#include "odomice/recording.hpp"
#include "odomice/simulator.hpp"

using namespace odomice;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

long vm_hwm_kb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

struct Data {
  SimulatedRobot robot;
  std::vector<Frame> frames;
  std::vector<DeviceInfo> devices;
  std::vector<MouseModel> mice;
  std::vector<int> device_to_mouse;
};

Data& data(double minutes) {
  static Data d = [minutes] {
    Data r;
    r.robot = default_simulated_robot();
    for (auto& m : r.robot.mice) m.poll_hz = 1000.0;
    SimulationOptions o;
    o.scenario = Scenario::arcs;
    o.duration_s = minutes * 60.0;
    auto src = make_simulator(r.robot, o);
    r.devices = src->devices();
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Frame> buf(1 << 16);
    for (;;) {
      auto n = src->read(buf);
      if (!n || *n == 0) break;
      r.frames.insert(r.frames.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(*n));
    }
    std::printf("simulated %.0f min of %zu mice at 1 kHz: %zu frames in %.2f s (%.2f M frames/s)\n",
                minutes, r.robot.mice.size(), r.frames.size(), seconds_since(t0),
                double(r.frames.size()) / seconds_since(t0) * 1e-6);
    for (const auto& m : r.robot.mice) r.mice.push_back(m.truth);
    r.device_to_mouse.resize(r.devices.size());
    std::iota(r.device_to_mouse.begin(), r.device_to_mouse.end(), 0);
    return r;
  }();
  return d;
}

double track_memory(const Data& d, const EstimatorOptions& o, std::size_t& steps) {
  Estimator est(d.mice, d.device_to_mouse, o);
  steps = 0;
  const StepCallback cb = [&steps](const Step&) { ++steps; };
  const auto t0 = std::chrono::steady_clock::now();
  for (const Frame& f : d.frames) est.push(f, cb);
  est.finish(cb);
  return seconds_since(t0);
}

void BM_track_in_memory(benchmark::State& state) {
  const Data& d = data(30.0);
  EstimatorOptions o;
  o.period_s = static_cast<double>(state.range(0)) * 1e-3;
  std::size_t steps = 0;
  for (auto _ : state) track_memory(d, o, steps);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * d.frames.size()));
}
BENCHMARK(BM_track_in_memory)->Arg(1)->Arg(10)->Arg(100)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  double minutes = 30.0;
  if (const char* m = std::getenv("ODOMICE_BENCH_MINUTES")) minutes = std::atof(m);
  const Data& d = data(minutes);
  std::printf("after generation: VmHWM %ld MiB (frames in memory: %zu MiB)\n", vm_hwm_kb() / 1024,
              d.frames.size() * sizeof(Frame) >> 20);
  for (Method method : {Method::twist, Method::paper}) {
    for (double period_ms : {1.0, 10.0, 100.0}) {
      EstimatorOptions o;
      o.method = method;
      o.period_s = period_ms * 1e-3;
      std::size_t steps = 0;
      const double s = track_memory(d, o, steps);
      const double fps = double(d.frames.size()) / s;
      std::printf("track %-5s %5.0f ms steps: %zu frames, %zu steps in %.3f s -> %.2f M frames/s "
                  "(target >= 2 M/s: %s)\n",
                  to_string(method), period_ms, d.frames.size(), steps, s, fps * 1e-6,
                  fps >= 2e6 ? "met" : "MISSED");
    }
  }
  std::printf("VmHWM %ld MiB\n", vm_hwm_kb() / 1024);

  // From a recording file: write once, then read + track.
  const std::string path = "/tmp/odomice-bench-track.yaml";
  {
    auto w = RecordingWriter::create(path, d.devices);
    if (!w) {
      std::printf("recording writer unavailable: %s\n", w.error().message.c_str());
    } else {
      const auto t0 = std::chrono::steady_clock::now();
      for (const Frame& f : d.frames) (void)(*w)->write(f);
      (void)(*w)->close();
      std::printf("wrote %s in %.2f s\n", path.c_str(), seconds_since(t0));
      auto src = open_recording(path);
      if (!src) {
        std::printf("open_recording failed: %s\n", src.error().message.c_str());
      } else {
        Estimator est(d.mice, d.device_to_mouse, EstimatorOptions{});
        std::size_t steps = 0, frames = 0;
        const StepCallback cb = [&steps](const Step&) { ++steps; };
        std::vector<Frame> buf(8192);
        const auto t1 = std::chrono::steady_clock::now();
        for (;;) {
          auto n = (*src)->read(buf);
          if (!n || *n == 0) break;
          frames += *n;
          for (std::size_t i = 0; i < *n; ++i) est.push(buf[i], cb);
        }
        est.finish(cb);
        const double s = seconds_since(t1);
        std::printf("track from recording (10 ms steps): %zu frames, %zu steps in %.2f s -> %.2f M frames/s\n",
                    frames, steps, s, double(frames) / s * 1e-6);
      }
      std::remove(path.c_str());
    }
  }
  std::printf("VmHWM %ld MiB\n", vm_hwm_kb() / 1024);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
