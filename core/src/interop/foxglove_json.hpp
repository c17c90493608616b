// foxglove_json: the JSON messages and JSON Schemas of odomice's channels
// (docs/remote-protocol.md), the one encoder of both the MCAP export and
// `odomice serve` (odomice_remote's channels.cpp), so a file and the live
// stream carry the same bytes. Hand-written builders: nlohmann's ordered
// objects cost more (commit 5baeb69: --speed 0 replay with a client on every
// channel 0.48 s with them, 0.30 s by hand). Internal to the project, not
// installed: in-tree users link odomice_foxglove_json (interop/sources.cmake).
//
// Channels: /odomice/pose (foxglove.PoseInFrame), /tf (foxglove.FrameTransform),
// /odomice/mice/<i>/pose (foxglove.PoseInFrame: mouse i's sensor in the world,
// oriented along its nose), /odomice/health (odomice.MouseHealth),
// /odomice/frames (odomice.RawFrames).
//
// Builders append to `out` (no allocation once it has grown) and write
// numbers in their shortest round-trip form; a non-finite number is 0 (JSON
// has no NaN), invalid UTF-8 in names becomes U+FFFD.
// Times are nanoseconds on the stream's clock, as {"sec","nsec"}.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "odomice/estimator.hpp"
#include "odomice/frame.hpp"
#include "odomice/pose.hpp"

namespace odomice::foxglove {

inline constexpr std::string_view kPoseTopic = "/odomice/pose";
inline constexpr std::string_view kTfTopic = "/tf";
inline constexpr std::string_view kHealthTopic = "/odomice/health";
inline constexpr std::string_view kFramesTopic = "/odomice/frames";
inline constexpr std::string_view kWorldFrame = "world";
inline constexpr std::string_view kRobotFrame = "robot";
std::string mouse_pose_topic(std::size_t mouse_index);  // /odomice/mice/<i>/pose

inline constexpr std::string_view kPoseInFrame = "foxglove.PoseInFrame";
inline constexpr std::string_view kFrameTransform = "foxglove.FrameTransform";
inline constexpr std::string_view kMouseHealth = "odomice.MouseHealth";
inline constexpr std::string_view kRawFrames = "odomice.RawFrames";

// JSON Schema text (encoding "jsonschema") of each schema name above.
std::string_view pose_in_frame_schema();
std::string_view mouse_pose_schema();  // foxglove.PoseInFrame, described as a mouse track
std::string_view frame_transform_schema();
std::string_view mouse_health_schema();
std::string_view raw_frames_schema();

// Stream time to nanoseconds, rounded to the µs first (frames are
// µs-stamped; steps' t_s are sums of µs); negative (and NaN) times: 0.
std::uint64_t to_ns(double t_s) noexcept;
std::uint64_t us_to_ns(std::int64_t t_us) noexcept;

void append_pose_in_frame(std::string& out, std::uint64_t t_ns, const Pose2& pose,
                          std::string_view frame_id = kWorldFrame);
void append_frame_transform(std::string& out, std::uint64_t t_ns, const Pose2& pose,
                            std::string_view parent = kWorldFrame,
                            std::string_view child = kRobotFrame);

// One calibrated mouse as health messages name it.
struct MouseLabel {
  std::string name;
  std::string port;
};
// Per calibrated mouse i: step.health[i], step.residual_m[i], step.outlier[i]
// and dropped_counts[i] (dropped markers seen so far).
void append_mouse_health(std::string& out, std::uint64_t t_ns, const Step& step,
                         std::span<const MouseLabel> mice,
                         std::span<const std::uint64_t> dropped_counts);

void append_raw_frames(std::string& out, std::uint64_t t_ns,
                       std::span<const DeviceInfo> devices, std::span<const Frame> frames);

// Appends `s` as a JSON string literal (quotes and escapes included).
void append_json_string(std::string& out, std::string_view s);
void append_json_number(std::string& out, double v);

}  // namespace odomice::foxglove
