// SPDX-License-Identifier: MIT
// odomice/foxglove_protocol.hpp — the names of odomice's remote protocol.
//
// docs/remote-protocol.md is the contract (Foxglove, Lichtblick, odomice-gui
// and other programs read it); every program of the project takes the names
// it fixes from here: the WebSocket subprotocol, the message-data framing,
// the topics and schema names of the channels, the wire names of the frame
// kinds and the close reasons of `odomice serve`. The MCAP export uses the
// same topics and schema names, so a file and the live stream look alike.
//
// The messages themselves are encoded by odomice/foxglove_json.hpp and
// decoded by odomice/foxglove_decode.hpp.
//
// Constants only, and C++17 on purpose: the websocketpp 0.8 translation unit
// of odomice_remote (C++17) includes it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace odomice::foxglove {

// The WebSocket subprotocol a client must offer.
inline constexpr std::string_view kSubprotocol = "foxglove.websocket.v1";

// Server → client binary "message data": opcode (1 byte), subscription id
// (u32 LE), log time in ns on the stream's clock (u64 LE), then the message.
inline constexpr unsigned char kMessageDataOpcode = 0x01;
inline constexpr std::size_t kMessageDataHeaderBytes = 1 + 4 + 8;

// Topics.
inline constexpr std::string_view kPoseTopic = "/odomice/pose";
inline constexpr std::string_view kTfTopic = "/tf";
inline constexpr std::string_view kHealthTopic = "/odomice/health";
inline constexpr std::string_view kFramesTopic = "/odomice/frames";
inline constexpr std::string_view kStatsTopic = "/odomice/stats";
// (The MCAP export's per-mouse tracks: mouse_pose_topic() in foxglove_json.hpp.)

// Schema names (schemaEncoding "jsonschema", message encoding "json").
inline constexpr std::string_view kPoseInFrame = "foxglove.PoseInFrame";
inline constexpr std::string_view kFrameTransform = "foxglove.FrameTransform";
inline constexpr std::string_view kMouseHealth = "odomice.MouseHealth";
inline constexpr std::string_view kRawFrames = "odomice.RawFrames";
inline constexpr std::string_view kServerStats = "odomice.ServerStats";

// Coordinate frames (REP 103).
inline constexpr std::string_view kWorldFrame = "world";
inline constexpr std::string_view kRobotFrame = "robot";

// RawFrames `kind` values (odomice::FrameKind; the wire names differ from
// to_string(FrameKind): "added", not "device_added").
inline constexpr std::string_view kKindMotion = "motion";
inline constexpr std::string_view kKindDropped = "dropped";
inline constexpr std::string_view kKindAdded = "added";
inline constexpr std::string_view kKindRemoved = "removed";

// Close reasons of the server's close (code 1001, going away). A client
// must not reconnect after kReplayFinishedReason: the served recording ended.
inline constexpr std::string_view kServerStoppingReason = "server stopping";
inline constexpr std::string_view kReplayFinishedReason = "replay finished";

}  // namespace odomice::foxglove
