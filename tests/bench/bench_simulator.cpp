// SPDX-License-Identifier: MIT
// Throughput of the simulator: one hour of 4 mice at 1 kHz (14.4 M polls),
// against a baseline that only draws the random numbers such a run needs
// (one jitter + two noise Gaussians per poll) — the floor of any simulator
// with these models. Prints frames/s and the ratio to the baseline.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "odomice/simulator.hpp"

using namespace odomice;

namespace {

constexpr double kHour_s = 3600.0;
constexpr int kMice = 4;
constexpr double kPollHz = 1000.0;

void simulate_hour(benchmark::State& state, bool noise) {
  SimulatedRobot robot = default_simulated_robot();
  for (auto& m : robot.mice) m.poll_hz = kPollHz;
  SimulationOptions options;
  options.scenario = Scenario::arcs;
  options.duration_s = kHour_s;
  options.noise = noise;
  std::vector<Frame> buffer(4096);
  std::size_t frames = 0;
  for (auto _ : state) {
    auto source = make_simulator(robot, options);
    for (;;) {
      auto n = source->read(buffer);
      if (!n || *n == 0) break;
      frames += *n;
      benchmark::DoNotOptimize(buffer.data());
    }
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["frames"] = static_cast<double>(frames) / static_cast<double>(state.iterations());
}

void BM_SimulateHour_4mice_1kHz(benchmark::State& state) { simulate_hour(state, true); }
void BM_SimulateHour_4mice_1kHz_NoNoise(benchmark::State& state) { simulate_hour(state, false); }

void BM_Baseline_RandomDrawsOnly(benchmark::State& state) {
  const auto polls = static_cast<std::size_t>(kHour_s * kPollHz * kMice);
  for (auto _ : state) {
    std::mt19937_64 timing(1), noise(2);
    std::normal_distribution<double> g1, g2;
    double acc = 0;
    for (std::size_t i = 0; i < polls; ++i) acc += g1(timing) + g2(noise) + g2(noise);
    benchmark::DoNotOptimize(acc);
  }
}

BENCHMARK(BM_SimulateHour_4mice_1kHz)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SimulateHour_4mice_1kHz_NoNoise)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Baseline_RandomDrawsOnly)->Unit(benchmark::kMillisecond)->Iterations(3);

// Keeps each benchmark's time per iteration to print the ratios at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) times_[r.benchmark_name()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  void print_ratios() const {
    const auto base = times_.find("BM_Baseline_RandomDrawsOnly/iterations:3");
    if (base == times_.end() || base->second <= 0) return;
    for (const auto& [name, t] : times_)
      if (name != base->first)
        std::printf("%s: %.2fx the random-draws baseline\n", name.c_str(), t / base->second);
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
