// SPDX-License-Identifier: MIT
// odomice/source.hpp — one interface for every origin of mouse data.
//
// Live evdev mice, a replayed recording and the built-in simulator all
// implement Source; the estimator, the calibration and the recorder consume
// Frames and never know where they came from (cf. libsigrok's demo driver
// living behind the same API as real hardware).
//
// Contract:
//  - devices() lists every device the stream may refer to; Frame::device is
//    an index into it. It is fixed for finite sources; a live source may
//    append devices (announced by a device_added frame first).
//  - read() fills `out` with the next frames in time order (a live source:
//    in time order per device; across devices a frame may come slightly
//    after a later one of another device) and returns how
//    many it wrote. A finite source returns 0 only at its end (then at_end()
//    is true). A live source returns 0 when nothing arrived within its poll
//    timeout, with at_end() false.
//  - After an error, read() keeps returning that error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"
#include "odomice/pose.hpp"

namespace odomice {

class Source {
 public:
  virtual ~Source() = default;
  Source() = default;
  Source(const Source&) = delete;
  Source& operator=(const Source&) = delete;

  virtual std::vector<DeviceInfo> devices() const = 0;
  virtual Result<std::size_t> read(std::span<Frame> out) = 0;
  virtual bool at_end() const = 0;

  // Human-readable origin for titles and logs, e.g. "recording run1.yaml".
  virtual std::string description() const = 0;

  // The robot's true trajectory when the source knows it (the simulator);
  // empty otherwise. Poses are in time order, t_s on the stream's clock.
  virtual std::vector<TimedPose> truth() const { return {}; }

  // A live source: how much later than its stamp a frame may be handed
  // over, beyond the reader's own scheduling (a robot's stream over the
  // network: its batching and jitter). The live idle rule holds its clock
  // back by at least this much (tracker.hpp). 0 for local devices.
  virtual std::int64_t delivery_latency_us() const { return 0; }
};

// Reads a finite source to its end, calling `on_frame(const Frame&)` for each
// frame in order. `on_frame` returns void, or a Status to stop at its first
// error. Returns the source's or on_frame's first error.
template <class OnFrame>
Status for_each_frame(Source& source, OnFrame&& on_frame) {
  std::vector<Frame> frames(8192);
  for (;;) {
    auto n = source.read(frames);
    if (!n) return std::move(n).error();
    if (*n == 0) return {};
    for (std::size_t i = 0; i < *n; ++i) {
      if constexpr (std::is_void_v<std::invoke_result_t<OnFrame&, const Frame&>>) {
        on_frame(frames[i]);
      } else {
        if (Status st = on_frame(frames[i]); !st) return st;
      }
    }
  }
}

}  // namespace odomice
