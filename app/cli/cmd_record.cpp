// SPDX-License-Identifier: MIT
// odomice record: live mice into a libinput-record YAML file (docs/design.md#recordings).
//
// Times are written relative to the first event (as `libinput record`
// does). The file is flushed at least every 500 ms, so after a crash it is
// readable up to the last flushed frame; SIGINT / SIGTERM close it cleanly.
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <algorithm>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "live_cli.hpp"
#include "odomice/live_source.hpp"
#include "odomice/recording.hpp"

namespace odomice::cli {
namespace {

constexpr auto kFlushEvery = std::chrono::milliseconds(500);

}  // namespace

int run_record(const RecordArgs& args) {
  install_stop_signals();
  LiveOptions options;
  options.grab = args.grab;
  auto opened = LiveSource::open(args.nodes, options);
  if (!opened) return report(opened.error());
  LiveSource& source = **opened;
  const auto devices = source.devices();
  auto writer = RecordingWriter::create(args.output, devices);
  if (!writer) return report(writer.error());

  std::fprintf(stderr, "odomice: recording %zu %s to %s%s\n", devices.size(),
               devices.size() == 1 ? "mouse" : "mice", args.output.c_str(),
               args.duration_s > 0 ? "" : " (Ctrl-C to stop)");
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_flush = start;
  std::optional<std::int64_t> origin_us;  // time of the first event
  std::uint64_t frames_written = 0;
  std::vector<Frame> frames(4096);

  auto write_frames = [&](std::size_t n) -> Status {
    for (std::size_t i = 0; i < n; ++i) {
      Frame f = frames[i];
      if (f.device >= devices.size()) continue;  // only with append_new_mice, which we do not set
      if (!origin_us) origin_us = f.t_us;
      f.t_us = std::max<std::int64_t>(0, f.t_us - *origin_us);
      if (auto st = (*writer)->write(f); !st) return st;
      if (f.kind == FrameKind::motion) ++frames_written;
    }
    return {};
  };

  bool timed_out = false;
  while (!stop_requested() && !timed_out) {
    auto n = source.read(frames);
    if (!n) return report(n.error());
    if (auto st = write_frames(*n); !st) return report(st.error());
    const auto now = Clock::now();
    if (now - last_flush >= kFlushEvery) {
      if (auto st = (*writer)->flush(); !st) return report(st.error());
      last_flush = now;
    }
    timed_out = args.duration_s > 0 && now - start >= std::chrono::duration<double>(args.duration_s);
  }
  // What the kernel already handed over still goes into the file.
  source.stop();
  while (!source.at_end()) {
    auto n = source.read(frames);
    if (!n) break;
    if (auto st = write_frames(*n); !st) return report(st.error());
  }
  if (auto st = (*writer)->close(); !st) return report(st.error());

  std::uint64_t dropped = 0;
  for (std::size_t i = 0; i < devices.size(); ++i) dropped += source.state(static_cast<DeviceIndex>(i)).dropped;
  std::fprintf(stderr, "odomice: recorded %llu frames, %llu dropped-event markers, to %s\n",
               static_cast<unsigned long long>(frames_written), static_cast<unsigned long long>(dropped),
               args.output.c_str());
  return kExitOk;
}

}  // namespace odomice::cli
