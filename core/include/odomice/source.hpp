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
#include <span>
#include <string>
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
};

}  // namespace odomice
