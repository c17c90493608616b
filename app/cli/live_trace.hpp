// SPDX-License-Identifier: MIT
// live_trace.hpp — the live estimator's input, written as it happens, when
// the environment variable ODOMICE_LIVE_TRACE names a file (live `odomice
// track`; not part of the command line).
//
// Live tracking depends on more than the frames: on the order the reader
// handed them over and on when the wall clock closed steps (the live idle
// rule's advances, odomice/tracker.hpp). This
// is all of it, so the run can be redone offline exactly: the device tests
// compare the live rows with it, and a bug report of a live run that went
// wrong can carry it. Text, one call per line, in call order:
//
//   # odomice live trace 1
//   device INDEX PORT NODE              (the source's devices, first)
//   push T_US DEVICE KIND DX DY         (KIND: to_string(FrameKind), frame.hpp)
//   advance T_US
//   finish
//
// Buffered (no flush per line): it costs the estimator's thread a
// formatted write per frame. A file that cannot be written is an error at
// open (the user asked for it); a write error later ends with ok() false.
#pragma once

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "odomice/frame.hpp"
#include "odomice/tracker.hpp"

namespace odomice::cli {

inline constexpr const char* kLiveTraceEnv = "ODOMICE_LIVE_TRACE";

// A StepSink of the live Tracker: its frames and idle advances, in order.
class LiveTrace final : public StepSink {
 public:
  LiveTrace() = default;
  ~LiveTrace() {
    if (file_) std::fclose(file_);
  }
  LiveTrace(const LiveTrace&) = delete;
  LiveTrace& operator=(const LiveTrace&) = delete;

  // Opens $ODOMICE_LIVE_TRACE (nothing when unset or empty); false when it
  // is set and cannot be opened.
  bool open_from_env(const std::vector<DeviceInfo>& devices) {
    const char* path = std::getenv(kLiveTraceEnv);
    if (!path || !*path) return true;
    path_ = path;
    file_ = std::fopen(path, "w");
    if (!file_) return false;
    device_count_ = devices.size();
    std::fprintf(file_, "# odomice live trace 1\n");
    for (std::size_t i = 0; i < devices.size(); ++i)
      std::fprintf(file_, "device %zu %s %s\n", i, or_dash(devices[i].port), or_dash(devices[i].node));
    return true;
  }

  void on_frame(const Frame& f) override {
    // A device a live source appended after open is not the estimator's.
    if (file_ && f.device < device_count_)
      std::fprintf(file_, "push %" PRId64 " %u %s %" PRId32 " %" PRId32 "\n", f.t_us, static_cast<unsigned>(f.device),
                   to_string(f.kind), f.dx, f.dy);
  }
  void on_step(const Step&) override {}
  void on_advance(std::int64_t t_us) override {
    if (file_) std::fprintf(file_, "advance %" PRId64 "\n", t_us);
  }
  // Writes the last line and closes; false on any write error.
  bool finish() {
    if (!file_) return true;
    std::fprintf(file_, "finish\n");
    const bool ok = std::ferror(file_) == 0;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    return ok && closed;
  }
  const std::string& path() const { return path_; }

 private:
  static const char* or_dash(const std::string& s) { return s.empty() ? "-" : s.c_str(); }

  std::FILE* file_ = nullptr;
  std::size_t device_count_ = 0;
  std::string path_;
};

}  // namespace odomice::cli
