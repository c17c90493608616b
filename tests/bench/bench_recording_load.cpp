// SPDX-License-Identifier: MIT
// Loading a large recording: odomice's line-oriented streaming reader vs
// yaml-cpp's YAML::LoadFile on the same file (the "just use a YAML library"
// baseline). The file (≥ 200 MB, 4 mice at 1 kHz, written by
// RecordingWriter) is generated once into /tmp. Prints both throughputs and
// their ratio; the target is ≥ 20×.
//
// yaml-cpp builds a DOM of ~40× the file's size (measured: 369 MB RSS for a
// 9 MB recording), so its run is skipped when MemAvailable is too small.
#include <benchmark/benchmark.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/stat.h>

#include "odomice/recording.hpp"

using namespace odomice;

namespace {

const std::string kPath = "/tmp/odomice_bench_recording_4mice.yaml";
constexpr long long kTargetBytes = 210'000'000;
double g_ours_best_s = 0, g_yaml_s = 0;  // best iteration of each, for the ratio

long long file_size(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? static_cast<long long>(st.st_size) : -1;
}

long long mem_available_bytes() {
  std::ifstream f("/proc/meminfo");
  std::string key;
  long long kb = 0;
  std::string unit;
  while (f >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return 0;
}

bool generate() {
  if (file_size(kPath) >= kTargetBytes) return true;
  std::vector<DeviceInfo> devices(4);
  for (int i = 0; i < 4; ++i) {
    devices[i].node = "/dev/input/event" + std::to_string(5 + i);
    devices[i].name = "Bench Mouse " + std::to_string(i);
    devices[i].phys = "usb-0000:00:14.0-" + std::to_string(i + 1) + "/input0";
    devices[i].port = port_from_phys(devices[i].phys);
    devices[i].bustype = 3;
    devices[i].mouse_dpi = 1000;
  }
  auto w = RecordingWriter::create(kPath, devices);
  if (!w) {
    std::fprintf(stderr, "%s\n", w.error().message.c_str());
    return false;
  }
  // 4 mice at 1 kHz with a phase offset each; counts vary so lines vary.
  std::uint32_t s = 1;
  for (std::int64_t t_ms = 1;; ++t_ms) {
    for (DeviceIndex d = 0; d < 4; ++d) {
      s = s * 1664525u + 1013904223u;
      const Frame f{t_ms * 1000 + 211 * d, d, FrameKind::motion, int(s >> 28) - 8, int((s >> 20) & 31) - 16};
      if (!(*w)->write(f)) return false;
    }
    if (t_ms % 20000 == 0) {
      if (!(*w)->flush()) return false;
      if (file_size(kPath) * 4 >= kTargetBytes) break;  // 3 more mice of the same size are spooled
    }
  }
  return bool((*w)->close());
}

void BM_odomice_open_recording(benchmark::State& state) {
  const double bytes = double(file_size(kPath));
  std::size_t frames = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    auto src = open_recording(kPath);
    if (!src) {
      state.SkipWithError(src.error().message.c_str());
      return;
    }
    std::array<Frame, 1024> batch;
    frames = 0;
    for (;;) {
      auto n = (*src)->read(batch);
      if (!n) {
        state.SkipWithError(n.error().message.c_str());
        return;
      }
      if (*n == 0) break;
      frames += *n;
    }
    benchmark::DoNotOptimize(frames);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (g_ours_best_s == 0 || dt < g_ours_best_s) g_ours_best_s = dt;
  }
  state.counters["frames"] = double(frames);
  state.counters["MB/s"] = benchmark::Counter(bytes / 1e6 * double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
}

void BM_yamlcpp_LoadFile(benchmark::State& state) {
  const double bytes = double(file_size(kPath));
  if (mem_available_bytes() < static_cast<long long>(bytes * 50)) {
    state.SkipWithError("not enough MemAvailable for yaml-cpp's DOM (needs ~40x the file)");
    return;
  }
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    YAML::Node n = YAML::LoadFile(kPath);
    benchmark::DoNotOptimize(n["devices"].size());
    g_yaml_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["MB/s"] = benchmark::Counter(bytes / 1e6 * double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
}

}  // namespace

BENCHMARK(BM_odomice_open_recording)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_yamlcpp_LoadFile)->Unit(benchmark::kSecond)->Iterations(1);

int main(int argc, char** argv) {
  if (!generate()) return 1;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  const double mb = double(file_size(kPath)) / 1e6;
  std::printf("\nfile: %s, %.1f MB, 4 devices\n", kPath.c_str(), mb);
  if (g_ours_best_s > 0) std::printf("odomice open_recording+read: %.3f s = %.0f MB/s (best iteration)\n", g_ours_best_s, mb / g_ours_best_s);
  if (g_yaml_s > 0) std::printf("yaml-cpp YAML::LoadFile:     %.3f s = %.1f MB/s\n", g_yaml_s, mb / g_yaml_s);
  if (g_ours_best_s > 0 && g_yaml_s > 0)
    std::printf("ratio: %.1fx (target >= 20x)\n", g_yaml_s / g_ours_best_s);
  else
    std::printf("ratio: not measured (a benchmark was skipped or filtered out)\n");
  return 0;
}
