// SPDX-License-Identifier: GPL-3.0-or-later
// RemoteSource: a robot's mice over the network — a Source fed by a Foxglove
// WebSocket client (docs/remote-protocol.md) subscribed to /odomice/frames,
// so the GUI's own estimator, mice table and plots run unchanged on a remote
// robot (`odomice serve` on it).
//
// The protocol's names, framing and message decoding are the core's
// (odomice/foxglove_decode.hpp, the inverse of what `odomice serve` and the
// MCAP export encode); this class holds only the socket, the reconnection
// and the re-timing. A RawFrames message that does not decode is skipped
// whole and counted (status().bad_messages).
//
// The client runs on its own thread (Qt WebSockets needs an event loop);
// read() takes the frames it queued, waiting up to 50 ms like a live source.
// devices() is the device list of the first RawFrames message (connect()
// waits for it): frames of devices that appear later are dropped and counted
// (the estimator's device → mouse map is fixed when the source opens).
//
// A dropped connection is retried with backoff (0.25 s doubling to 4 s),
// except when the server closes with "replay finished" (`odomice serve
// --exit-at-end` at the end of its recording): then status() says so, no
// gap is counted, and at_end() turns true once the last frames were read.
// Motion while disconnected is lost: status() counts such gaps, and the
// window marks where they were in the path. Times: the robot's stream clock
// (its CLOCK_MONOTONIC, or a served recording's file time) is not this
// machine's, so frames are re-timed by a constant offset onto the local
// CLOCK_MONOTONIC, 100 ms ahead (the GUI advances a live estimator on it
// while no frame comes). The offset only grows: for a frame that would fall
// behind the local clock, at a pause of the robot's stream (>= 50 ms
// without frames: raised in motion, it inserted a false stop as long as the
// network's delay) or after a reconnection, and — a restarted server whose
// clock starts over — behind the last frame; steps keep the robot's spacing.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "odomice/error.hpp"
#include "odomice/source.hpp"

namespace odomice::ui {

inline constexpr const char* kDefaultRobotAddress = "127.0.0.1:8765";

struct RemoteStatus {
  bool connected = false;
  std::string state;                 // one line for the status bar
  std::uint64_t gaps = 0;            // connections lost after frames had come
  std::uint64_t frames = 0;          // frames delivered
  std::uint64_t dropped_frames = 0;  // frames of devices unknown when the source opened
  std::uint64_t bad_messages = 0;    // frames messages that did not decode (none of them used)
  std::string last_bad_message;      // the decoder's error for the latest of those
  bool ended = false;                // the server's replay finished (no reconnecting)
};

class RemoteSource : public Source {
 public:
  // `address` is HOST:PORT (or a ws:// URL). Waits up to `first_frames` for
  // the first RawFrames message; errors name the address.
  static Result<std::unique_ptr<RemoteSource>> connect(
      const std::string& address, std::chrono::milliseconds first_frames = std::chrono::seconds(5));
  ~RemoteSource() override;

  std::vector<DeviceInfo> devices() const override;
  Result<std::size_t> read(std::span<Frame> out) override;
  bool at_end() const override;  // the replay finished and every frame was read
  std::string description() const override;
  // The re-timing lead (kMarginUs): the idle clock stays that far behind.
  std::int64_t delivery_latency_us() const override;

  RemoteStatus status() const;  // thread-safe
  // The status of the most recently connected RemoteSource that is still
  // open (the window reads it on its own timer: the acquisition thread only
  // publishes news, and none comes while the network is down).
  static std::optional<RemoteStatus> latest_status();

  struct Impl;

 private:
  explicit RemoteSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace odomice::ui
