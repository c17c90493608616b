// SPDX-License-Identifier: MIT
// End-to-end tracking throughput and memory: 30 minutes (ODOMICE_BENCH_MINUTES)
// of 4 mice at 1 kHz from the simulator (arcs).
//
//  1. From a file (what `odomice track REC.yaml` does): the recording is
//     written once to /tmp by RecordingWriter, streamed from the simulator,
//     and reused while its size matches the .meta beside it. Timed:
//     open_recording + read (the reader alone, the baseline), then
//     open_recording + read + Estimator at 10 ms and 1 ms steps. Target
//     (issue 2): >= 2 M frames/s end to end. Peak memory (VmHWM, reset
//     before each run through /proc/self/clear_refs) is printed per run.
//  2. In memory: the same frames pre-generated into a vector and pushed
//     through Estimator (the estimator alone, for both methods and 1/10/100 ms).
// Ratios against the baselines of the same run are printed. Set
// ODOMICE_BENCH_FILE_ONLY=1 to skip part 2, ODOMICE_BENCH_PERIOD_MS=N to
// track the file at N ms only, ODOMICE_BENCH_REPS=N for the best of N (3);
// e.g. under callgrind: ODOMICE_BENCH_MINUTES=1 ODOMICE_BENCH_FILE_ONLY=1
// ODOMICE_BENCH_REPS=1 ODOMICE_BENCH_PERIOD_MS=1.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numeric>
#include <optional>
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

// CPU time of this process (user + system): on a shared, loaded machine it
// varies less than the wall-clock time, which waits for other processes.
double cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

long status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while (std::getline(in, line))
    if (line.compare(0, n, key) == 0) return std::stol(line.substr(n));
  return -1;
}
long vm_hwm_kb() { return status_kb("VmHWM:"); }
long vm_rss_kb() { return status_kb("VmRSS:"); }

// Resets VmHWM to the current RSS (Linux >= 4.0); false when not possible.
bool reset_hwm() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.flush();
  return bool(f);
}

long long file_size(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? static_cast<long long>(st.st_size) : -1;
}

SimulatedRobot bench_robot() {
  SimulatedRobot robot = default_simulated_robot();
  for (auto& m : robot.mice) m.poll_hz = 1000.0;
  return robot;
}

SimulationOptions bench_options(double minutes) {
  SimulationOptions o;
  o.scenario = Scenario::arcs;
  o.duration_s = minutes * 60.0;
  return o;
}

struct Mapping {
  std::vector<MouseModel> mice;
  std::vector<int> device_to_mouse;
};

Mapping truth_mapping(const SimulatedRobot& robot) {
  Mapping m;
  for (const auto& mouse : robot.mice) m.mice.push_back(mouse.truth);
  m.device_to_mouse.resize(robot.mice.size());
  std::iota(m.device_to_mouse.begin(), m.device_to_mouse.end(), 0);
  return m;
}

// ---- 1. from a recording file ----------------------------------------------

struct RecordingFile {
  std::string path;
  std::size_t frames = 0;
  long long bytes = 0;
};

// Writes the recording once; reused while PATH.meta ("frames bytes") matches
// the file's size.
std::optional<RecordingFile> recording_file(double minutes) {
  RecordingFile r;
  r.path = "/tmp/odomice-bench-track-" + std::to_string(static_cast<long>(std::lround(minutes * 60))) +
           "s-4mice-1khz.yaml";
  const std::string meta = r.path + ".meta";
  {
    std::ifstream in(meta);
    if (in >> r.frames >> r.bytes && r.bytes == file_size(r.path)) {
      std::printf("reusing %s (%.1f MB, %zu frames)\n", r.path.c_str(), double(r.bytes) * 1e-6, r.frames);
      return r;
    }
  }
  const SimulatedRobot robot = bench_robot();
  auto src = make_simulator(robot, bench_options(minutes));
  auto w = RecordingWriter::create(r.path, src->devices());
  if (!w) {
    std::printf("recording writer unavailable: %s\n", w.error().message.c_str());
    return std::nullopt;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Frame> buf(1 << 14);
  r.frames = 0;
  for (;;) {
    auto n = src->read(buf);
    if (!n || *n == 0) break;
    for (std::size_t i = 0; i < *n; ++i)
      if (!(*w)->write(buf[i])) return std::nullopt;
    r.frames += *n;
  }
  if (!(*w)->close()) return std::nullopt;
  r.bytes = file_size(r.path);
  std::ofstream(meta) << r.frames << ' ' << r.bytes << '\n';
  std::printf("wrote %s (%.1f MB, %zu frames) in %.2f s\n", r.path.c_str(), double(r.bytes) * 1e-6, r.frames,
              seconds_since(t0));
  return r;
}

struct FileRun {
  double s = 0, cpu_s = 0;
  std::size_t frames = 0, steps = 0;
  long hwm_kb = -1, rss_before_kb = -1;
  Pose2 pose;
};

// open_recording + read everything (+ Estimator when `track`).
std::optional<FileRun> run_file(const RecordingFile& rec, const Mapping& map, bool track, double period_ms) {
  FileRun r;
  const bool hwm_ok = reset_hwm();
  r.rss_before_kb = vm_rss_kb();
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  auto src = open_recording(rec.path);
  if (!src) {
    std::printf("open_recording failed: %s\n", src.error().message.c_str());
    return std::nullopt;
  }
  EstimatorOptions o;
  o.period_s = period_ms * 1e-3;
  Estimator est(map.mice, map.device_to_mouse, o);
  const StepCallback cb = [&r](const Step&) { ++r.steps; };
  std::vector<Frame> buf(8192);  // as `odomice track` reads
  for (;;) {
    auto n = (*src)->read(buf);
    if (!n) {
      std::printf("read failed: %s\n", n.error().message.c_str());
      return std::nullopt;
    }
    if (*n == 0) break;
    r.frames += *n;
    if (track)
      for (std::size_t i = 0; i < *n; ++i) est.push(buf[i], cb);
  }
  if (track) est.finish(cb);
  r.s = seconds_since(t0);
  r.cpu_s = cpu_seconds() - cpu0;
  r.pose = est.pose();
  if (hwm_ok) r.hwm_kb = vm_hwm_kb();
  return r;
}

void print_file_run(const char* what, const RecordingFile& rec, const FileRun& r) {
  std::printf("%-34s %zu frames%s in %.3f s -> %.2f M frames/s, %.0f MB/s (CPU %.3f s -> %.2f M frames/s); "
              "VmHWM %ld MiB (+%ld MiB over the RSS before)\n",
              what, r.frames, r.frames == rec.frames ? "" : " (COUNT MISMATCH)", r.s,
              double(r.frames) / r.s * 1e-6, double(rec.bytes) / r.s * 1e-6, r.cpu_s,
              double(r.frames) / r.cpu_s * 1e-6, r.hwm_kb / 1024, (r.hwm_kb - r.rss_before_kb) / 1024);
}

// Best of `reps` runs (the machine is shared: the minimum is the least disturbed).
std::optional<FileRun> best_file_run(const RecordingFile& rec, const Mapping& map, bool track, double period_ms,
                                     int reps) {
  std::optional<FileRun> best;
  for (int i = 0; i < reps; ++i) {
    auto r = run_file(rec, map, track, period_ms);
    if (!r) return std::nullopt;
    if (!best || r->s < best->s) best = r;
  }
  return best;
}

// ---- 2. in memory -----------------------------------------------------------

struct Data {
  std::vector<Frame> frames;
  Mapping map;
};

Data& data(double minutes) {
  static Data d = [minutes] {
    Data r;
    const SimulatedRobot robot = bench_robot();
    auto src = make_simulator(robot, bench_options(minutes));
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Frame> buf(1 << 16);
    for (;;) {
      auto n = src->read(buf);
      if (!n || *n == 0) break;
      r.frames.insert(r.frames.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(*n));
    }
    std::printf("simulated %.0f min of %zu mice at 1 kHz: %zu frames in %.2f s (%.2f M frames/s)\n",
                minutes, robot.mice.size(), r.frames.size(), seconds_since(t0),
                double(r.frames.size()) / seconds_since(t0) * 1e-6);
    r.map = truth_mapping(robot);
    return r;
  }();
  return d;
}

double track_memory(const Data& d, const EstimatorOptions& o, std::size_t& steps) {
  Estimator est(d.map.mice, d.map.device_to_mouse, o);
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
  const bool file_only = std::getenv("ODOMICE_BENCH_FILE_ONLY") != nullptr;
  int reps = 3;
  if (const char* r = std::getenv("ODOMICE_BENCH_REPS")) reps = std::max(1, std::atoi(r));

  // 1. From the recording file, before anything big is in memory (VmHWM).
  const Mapping map = truth_mapping(bench_robot());
  double reader_fps = 0, e2e_fps_10 = 0;
  if (const auto rec = recording_file(minutes)) {
    std::printf("best of %d runs each:\n", reps);
    const auto reader = best_file_run(*rec, map, false, 10.0, reps);
    if (reader) {
      print_file_run("read only (baseline):", *rec, *reader);
      reader_fps = double(reader->frames) / reader->s;
    }
    std::vector<double> periods{10.0, 1.0};
    if (const char* p = std::getenv("ODOMICE_BENCH_PERIOD_MS")) periods = {std::atof(p)};
    for (double period_ms : periods) {
      const auto r = best_file_run(*rec, map, true, period_ms, reps);
      if (!r) continue;
      char what[64];
      std::snprintf(what, sizeof what, "read + track, %2.0f ms steps:", period_ms);
      print_file_run(what, *rec, *r);
      const double fps = double(r->frames) / r->s;
      if (period_ms == 10.0) e2e_fps_10 = fps;
      std::printf("  %zu steps, final pose (%.4f m, %.4f m, %.4f rad); %.2fx the reader alone's time; "
                  "target >= 2 M frames/s: %s\n",
                  r->steps, r->pose.x_m, r->pose.y_m, r->pose.phi_rad,
                  reader_fps > 0 ? reader_fps / fps : 0.0, fps >= 2e6 ? "met" : "MISSED");
    }
  }
  if (file_only) return 0;

  // 2. In memory.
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
                  "(target >= 2 M/s: %s)",
                  to_string(method), period_ms, d.frames.size(), steps, s, fps * 1e-6,
                  fps >= 2e6 ? "met" : "MISSED");
      if (method == Method::twist && period_ms == 10.0 && e2e_fps_10 > 0)
        std::printf("; from the file: %.2fx this time", fps / e2e_fps_10);
      std::printf("\n");
    }
  }
  std::printf("VmHWM %ld MiB\n", vm_hwm_kb() / 1024);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
