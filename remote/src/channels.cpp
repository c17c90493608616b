// SPDX-License-Identifier: MIT
// The served channels: the core's topics, schemas and encoders
// (odomice/foxglove_json.hpp) under the server's channel ids.
#include "odomice/remote/channels.hpp"

#include <span>

namespace odomice::remote {

const std::vector<ServerChannel>& channel_specs() {
  static const std::vector<ServerChannel> specs{
      {static_cast<std::uint32_t>(Channel::pose), foxglove::kPoseTopic, foxglove::kPoseInFrame,
       foxglove::pose_in_frame_schema()},
      {static_cast<std::uint32_t>(Channel::tf), foxglove::kTfTopic, foxglove::kFrameTransform,
       foxglove::frame_transform_schema()},
      {static_cast<std::uint32_t>(Channel::health), foxglove::kHealthTopic, foxglove::kMouseHealth,
       foxglove::mouse_health_schema()},
      {static_cast<std::uint32_t>(Channel::frames), foxglove::kFramesTopic, foxglove::kRawFrames,
       foxglove::raw_frames_schema()},
      {static_cast<std::uint32_t>(Channel::stats), foxglove::kStatsTopic, foxglove::kServerStats,
       foxglove::server_stats_schema()},
  };
  return specs;
}

// The per-step messages go out 100 times a second from the estimator's
// thread: the core's hand-written builders (see foxglove_json.hpp).
std::string encode_pose(const Step& step) {
  std::string out;
  out.reserve(192);
  foxglove::append_pose_in_frame(out, log_time_ns_from_s(step.t_s), step.pose);
  return out;
}

std::string encode_transform(const Step& step) {
  std::string out;
  out.reserve(192);
  foxglove::append_frame_transform(out, log_time_ns_from_s(step.t_s), step.pose);
  return out;
}

std::string encode_health(const Step& step, const std::vector<MouseLabel>& mice,
                          const std::vector<std::uint64_t>& dropped_count, bool corrected) {
  std::string out;
  out.reserve(96 + 320 * mice.size());
  foxglove::append_mouse_health(out, log_time_ns_from_s(step.t_s), step, mice, dropped_count, corrected);
  return out;
}

std::string encode_frames(std::int64_t t_us, const std::vector<DeviceInfo>& devices,
                          const Frame* frames, std::size_t count) {
  std::string out;
  out.reserve(128 + 64 * devices.size() + 64 * count);
  foxglove::append_raw_frames(out, log_time_ns(t_us), devices, std::span<const Frame>(frames, count));
  return out;
}

std::string encode_stats(std::uint64_t t_ns, const std::vector<ClientStats>& clients) {
  std::vector<foxglove::ClientQueueStats> connected;
  connected.reserve(clients.size());
  for (const ClientStats& c : clients)
    if (c.connected) connected.push_back({c.id, c.queued, c.dropped_messages});
  std::string out;
  out.reserve(64 + 64 * connected.size());
  foxglove::append_server_stats(out, t_ns, connected);
  return out;
}

}  // namespace odomice::remote
