// SPDX-License-Identifier: MIT
// odomice/foxglove_decode.hpp — reading odomice's remote protocol as a client
// (docs/remote-protocol.md): the server's binary message data, its
// `advertise`, and the /odomice/frames (odomice.RawFrames) messages that
// odomice-gui's "Connect to robot…" runs its estimator on. The inverse of
// odomice/foxglove_json.hpp: decode_raw_frames(append_raw_frames(t, d, f))
// gives back t, d's node / name / port and f exactly.
//
// decode_raw_frames is strict about what the schema requires and lenient
// about the rest: keys may come in any order, unknown keys (anywhere) are
// ignored, as readers of a format that may grow should. It fails, with one
// line of at most ~200 printable ASCII characters naming the field (e.g.
// `frames[3].device: 2 is not an index of devices (2 listed)`), on: input
// over max_bytes, JSON that is not valid (including invalid UTF-8), a
// required key missing, a value of the wrong type or out of its range
// (integers that are not integers, nsec beyond 999999999, dx beyond int32,
// devices[i].index not i, a kind outside motion / dropped / added / removed,
// a frame naming a device the message does not list), more devices, frames
// or string bytes than the limits.
// Bounds: the parse streams (no document tree) and nothing is sized from
// what a message claims: memory is at most the limits' worth of devices and
// frames plus the longest JSON token, whatever the input. Nesting depth
// costs one bit per level (nlohmann's SAX parser; no recursion).
//
// Pure functions, thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"

namespace odomice::foxglove {

struct RawFramesLimits {
  std::size_t max_bytes = 16u << 20;      // a 10 ms batch is a few KiB
  std::size_t max_devices = 256;
  std::size_t max_frames = 262'144;        // ~6 MiB of Frame
  std::size_t max_string_bytes = 4096;     // a device's name, port or node
};

// One decoded /odomice/frames message.
struct RawFrames {
  std::uint64_t t_ns = 0;  // its timestamp (the stream's clock)
  // index = position. Only node, name and port travel; phys is set to port
  // (what port_from_phys() maps back to port), the ids stay 0.
  std::vector<DeviceInfo> devices;
  std::vector<Frame> frames;  // Frame.device < devices.size()
};

Result<RawFrames> decode_raw_frames(std::string_view json, const RawFramesLimits& limits = {});

// A binary message from the server: opcode 0x01, subscription id (u32 LE),
// log time (u64 LE), payload. nullopt for a shorter message or another opcode.
struct MessageData {
  std::uint32_t subscription_id = 0;
  std::uint64_t log_time_ns = 0;
  std::string_view payload;  // points into the input
};
std::optional<MessageData> decode_message_data(std::string_view binary) noexcept;

// The id the server advertised `topic` under, when `text` is an `advertise`
// message listing it (the first such channel); nullopt for any other text
// message, a message over 1 MiB, or one that is not valid JSON.
std::optional<std::uint32_t> advertised_channel_id(std::string_view text, std::string_view topic);

}  // namespace odomice::foxglove
