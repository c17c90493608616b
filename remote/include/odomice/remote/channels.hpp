// SPDX-License-Identifier: MIT
// odomice/remote/channels.hpp — the channels odomice serves and their JSON.
//
// docs/remote-protocol.md is the contract (H4's GUI client and any Foxglove /
// Lichtblick viewer read it): five JSON-encoded channels, each advertised
// with the JSON Schema text below (schemaEncoding "jsonschema"). Message log
// times are the stream's clock (CLOCK_MONOTONIC of the frames) in ns.
//
// The encoders are pure functions (no server, no network) so tests can check
// them and the replay loop can skip them when nobody subscribed. Topics,
// schemas and encodings are the core's (odomice/foxglove_json.hpp, also the
// MCAP export's and odomice-gui's): one encoding, the same bytes in a file
// and on the wire.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "odomice/estimator.hpp"
#include "odomice/foxglove_json.hpp"
#include "odomice/frame.hpp"
#include "odomice/mouse_model.hpp"
#include "odomice/remote/foxglove_server.hpp"

namespace odomice::remote {

enum class Channel : std::uint32_t { pose = 1, tf = 2, health = 3, frames = 4, stats = 5 };
inline constexpr std::size_t kChannelCount = 5;

// All channels, in id order (ServerChannel::id = the Channel value).
const std::vector<ServerChannel>& channel_specs();

// Stream time in µs (or s, rounded to the µs) → the Foxglove log time in ns
// (negative times clamp to 0), as the MCAP export stamps its messages.
inline std::uint64_t log_time_ns(std::int64_t t_us) noexcept { return foxglove::us_to_ns(t_us); }
inline std::uint64_t log_time_ns_from_s(double t_s) noexcept { return foxglove::to_ns(t_s); }

// /odomice/pose (foxglove.PoseInFrame) and /tf (foxglove.FrameTransform) of one step.
std::string encode_pose(const Step& step);
std::string encode_transform(const Step& step);

// One calibrated mouse as the health channel names it.
using MouseLabel = foxglove::MouseLabel;
// /odomice/health (odomice.MouseHealth). `dropped_count[i]`: dropped markers
// (SYN_DROPPED / discarded reports) seen for mouse i so far; `corrected`:
// a step since the previous health message corrected the past (the channel
// is thinned to 10 Hz: step.corrected alone would be lost).
std::string encode_health(const Step& step, const std::vector<MouseLabel>& mice,
                          const std::vector<std::uint64_t>& dropped_count, bool corrected);
inline std::string encode_health(const Step& step, const std::vector<MouseLabel>& mice,
                                 const std::vector<std::uint64_t>& dropped_count) {
  return encode_health(step, mice, dropped_count, step.corrected);
}

// /odomice/frames (odomice.RawFrames): a batch of raw frames stamped `t_us`
// (the last frame's time), with the source's device list repeated.
std::string encode_frames(std::int64_t t_us, const std::vector<DeviceInfo>& devices,
                          const Frame* frames, std::size_t count);

// /odomice/stats (odomice.ServerStats).
std::string encode_stats(std::uint64_t log_time_ns, const std::vector<ClientStats>& clients);

}  // namespace odomice::remote
