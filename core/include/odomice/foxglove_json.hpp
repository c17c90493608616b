// SPDX-License-Identifier: MIT
// odomice/foxglove_json.hpp — the JSON messages and JSON Schemas of
// odomice's channels (docs/remote-protocol.md), the one encoder of the MCAP
// export (run_mcap.hpp), `odomice serve` (odomice_remote) and odomice-gui's
// subscribe request, so a file and the live stream carry the same bytes.
// Decoding: odomice/foxglove_decode.hpp; topic and schema names:
// odomice/foxglove_protocol.hpp.
//
// Channels: /odomice/pose (foxglove.PoseInFrame), /tf (foxglove.FrameTransform),
// /odomice/mice/<i>/pose (foxglove.PoseInFrame: mouse i's sensor in the world,
// oriented along its nose; MCAP only), /odomice/health (odomice.MouseHealth),
// /odomice/frames (odomice.RawFrames), /odomice/stats (odomice.ServerStats;
// the server only).
//
// Builders append to `out` (no allocation once it has grown) and write
// numbers in their shortest round-trip form; a non-finite number is 0 (JSON
// has no NaN), invalid UTF-8 in names becomes U+FFFD. Hand-written rather
// than nlohmann's ordered objects: those cost more (a --speed 0 replay with
// a client on every channel took 0.48 s with them, 0.30 s by hand).
// Times are nanoseconds on the stream's clock, as {"sec","nsec"}.
// Pure functions, thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "odomice/estimator.hpp"
#include "odomice/foxglove_protocol.hpp"
#include "odomice/frame.hpp"
#include "odomice/pose.hpp"

namespace odomice::foxglove {

std::string mouse_pose_topic(std::size_t mouse_index);  // /odomice/mice/<i>/pose

// JSON Schema text (encoding "jsonschema") of each schema name of
// foxglove_protocol.hpp, as docs/remote-protocol.md quotes it.
std::string_view pose_in_frame_schema();
std::string_view mouse_pose_schema();  // foxglove.PoseInFrame, described as a mouse track
std::string_view frame_transform_schema();
std::string_view mouse_health_schema();
std::string_view raw_frames_schema();
std::string_view server_stats_schema();

// Stream time to nanoseconds, rounded to the µs first (frames are
// µs-stamped; steps' t_s are sums of µs); negative (and NaN) times: 0.
std::uint64_t to_ns(double t_s) noexcept;
std::uint64_t us_to_ns(std::int64_t t_us) noexcept;

// RawFrames `kind` of a frame ("motion", "dropped", "added", "removed"), and back.
std::string_view frame_kind_name(FrameKind kind) noexcept;
std::optional<FrameKind> frame_kind_from_name(std::string_view name) noexcept;

void append_pose_in_frame(std::string& out, std::uint64_t t_ns, const Pose2& pose,
                          std::string_view frame_id = kWorldFrame);
void append_frame_transform(std::string& out, std::uint64_t t_ns, const Pose2& pose,
                            std::string_view parent = kWorldFrame,
                            std::string_view child = kRobotFrame);

// One calibrated mouse as health messages name it, with the tracking speed
// limit it is held to (odomice/speed_limit.hpp).
struct MouseLabel {
  std::string name;
  std::string port;
  double max_speed_mps = kDefaultMaxSensorSpeedMps;
};
// Per calibrated mouse i: step.health[i] as `status` with its explain() as
// `reason`, step.residual_m[i], step.outlier[i], dropped_counts[i] (dropped
// markers seen so far), step.sensor_speed_mps[i] and mice[i].max_speed_mps;
// and the step's `coasted` flag and `corrected` (step.corrected, or
// `corrected` of the second form: a stream that thins the messages says
// whether any step since its previous message corrected the past).
void append_mouse_health(std::string& out, std::uint64_t t_ns, const Step& step,
                         std::span<const MouseLabel> mice,
                         std::span<const std::uint64_t> dropped_counts);
void append_mouse_health(std::string& out, std::uint64_t t_ns, const Step& step,
                         std::span<const MouseLabel> mice,
                         std::span<const std::uint64_t> dropped_counts, bool corrected);

// The device list (index = position) and the frames (Frame.device indexes it).
void append_raw_frames(std::string& out, std::uint64_t t_ns,
                       std::span<const DeviceInfo> devices, std::span<const Frame> frames);

// One connected client of /odomice/stats.
struct ClientQueueStats {
  std::uint32_t id = 0;
  std::uint64_t queued = 0;            // messages waiting in its queue
  std::uint64_t dropped_messages = 0;  // dropped since it connected (queue full)
};
void append_server_stats(std::string& out, std::uint64_t t_ns,
                         std::span<const ClientQueueStats> clients);

// A client's request for one channel:
// {"op":"subscribe","subscriptions":[{"channelId":C,"id":S}]}.
std::string subscribe_message(std::uint32_t subscription_id, std::uint32_t channel_id);

// Appends `s` as a JSON string literal (quotes and escapes included).
void append_json_string(std::string& out, std::string_view s);
void append_json_number(std::string& out, double v);

}  // namespace odomice::foxglove
