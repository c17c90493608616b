// The served channels: JSON Schema texts and the message encoders.
// docs/remote-protocol.md quotes these schema texts verbatim (a unit test
// checks that it still does).
#include "odomice/remote/channels.hpp"

#include <span>

#include <nlohmann/json.hpp>

namespace odomice::remote {
namespace {

using ojson = nlohmann::ordered_json;

// The stream's own channel (the others' schemas are the core's, shared
// with the MCAP export).
constexpr std::string_view kStatsSchema =
    R"json({"title":"odomice.ServerStats","description":"Per-client queue state of the server, 1 Hz","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"clients":{"type":"array","items":{"type":"object","properties":{"id":{"type":"integer"},"queued":{"type":"integer","description":"messages waiting in its queue"},"dropped_messages":{"type":"integer","description":"messages dropped (queue full, oldest first) since it connected"}},"required":["id","queued","dropped_messages"]}}},"required":["timestamp","clients"]})json";

ojson time_json(std::uint64_t t_ns) {
  ojson t = ojson::object();
  t["sec"] = t_ns / 1000000000u;
  t["nsec"] = t_ns % 1000000000u;
  return t;
}

// Names come from devices and files: never let invalid UTF-8 throw.
std::string dump(const ojson& j) { return j.dump(-1, ' ', false, ojson::error_handler_t::replace); }

}  // namespace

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
      {static_cast<std::uint32_t>(Channel::stats), "/odomice/stats", "odomice.ServerStats", kStatsSchema},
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
                          const std::vector<std::uint64_t>& dropped_count) {
  std::string out;
  out.reserve(64 + 160 * mice.size());
  foxglove::append_mouse_health(out, log_time_ns_from_s(step.t_s), step, mice, dropped_count);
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
  ojson j = ojson::object();
  j["timestamp"] = time_json(t_ns);
  ojson list = ojson::array();
  for (const ClientStats& c : clients) {
    if (!c.connected) continue;
    ojson o = ojson::object();
    o["id"] = c.id;
    o["queued"] = c.queued;
    o["dropped_messages"] = c.dropped_messages;
    list.push_back(std::move(o));
  }
  j["clients"] = std::move(list);
  return dump(j);
}

}  // namespace odomice::remote
