// The served channels: JSON Schema texts and the message encoders.
// docs/remote-protocol.md quotes these schema texts verbatim (a unit test
// checks that it still does).
#include "odomice/remote/channels.hpp"

#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

namespace odomice::remote {
namespace {

using ojson = nlohmann::ordered_json;

// foxglove.PoseInFrame, as Foxglove's own schema (a subset: the fields we send).
constexpr std::string_view kPoseSchema =
    R"json({"title":"foxglove.PoseInFrame","description":"The robot's pose in the world frame, one per estimator step","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"frame_id":{"type":"string"},"pose":{"type":"object","properties":{"position":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}},"required":["x","y","z"]},"orientation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}},"required":["x","y","z","w"]}},"required":["position","orientation"]}},"required":["timestamp","frame_id","pose"]})json";

constexpr std::string_view kTransformSchema =
    R"json({"title":"foxglove.FrameTransform","description":"world -> robot, one per estimator step","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"parent_frame_id":{"type":"string"},"child_frame_id":{"type":"string"},"translation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}},"required":["x","y","z"]},"rotation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}},"required":["x","y","z","w"]}},"required":["timestamp","parent_frame_id","child_frame_id","translation","rotation"]})json";

constexpr std::string_view kHealthSchema =
    R"json({"title":"odomice.MouseHealth","description":"Per-mouse health of the latest estimator step, at most 10 Hz","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"mice":{"type":"array","items":{"type":"object","properties":{"index":{"type":"integer","description":"calibrated mouse index"},"name":{"type":"string"},"port":{"type":"string"},"status":{"type":"string","enum":["ok","outlier","silent","dropped","removed"]},"residual_m":{"type":"number","description":"|d_i - (V + Omega J m_i)| of the step, metres"},"outlier":{"type":"boolean"},"dropped_count":{"type":"integer","description":"dropped-event markers seen so far"}},"required":["index","name","port","status","residual_m","outlier","dropped_count"]}}},"required":["timestamp","mice"]})json";

constexpr std::string_view kFramesSchema =
    R"json({"title":"odomice.RawFrames","description":"A batch of raw mouse frames (REL_X/REL_Y sums between SYN_REPORTs) with the source's device list","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"devices":{"type":"array","items":{"type":"object","properties":{"index":{"type":"integer","description":"Frame.device refers to it"},"name":{"type":"string"},"port":{"type":"string"},"node":{"type":"string"}},"required":["index","name","port","node"]}},"frames":{"type":"array","items":{"type":"object","properties":{"t_us":{"type":"integer","description":"kernel timestamp, microseconds (CLOCK_MONOTONIC)"},"device":{"type":"integer"},"kind":{"type":"string","enum":["motion","dropped","added","removed"]},"dx":{"type":"integer"},"dy":{"type":"integer"}},"required":["t_us","device","kind","dx","dy"]}}},"required":["timestamp","devices","frames"]})json";

constexpr std::string_view kStatsSchema =
    R"json({"title":"odomice.ServerStats","description":"Per-client queue state of the server, 1 Hz","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"clients":{"type":"array","items":{"type":"object","properties":{"id":{"type":"integer"},"queued":{"type":"integer","description":"messages waiting in its queue"},"dropped_messages":{"type":"integer","description":"messages dropped (queue full, oldest first) since it connected"}},"required":["id","queued","dropped_messages"]}}},"required":["timestamp","clients"]})json";

ojson time_json(std::uint64_t t_ns) {
  ojson t = ojson::object();
  t["sec"] = t_ns / 1000000000u;
  t["nsec"] = t_ns % 1000000000u;
  return t;
}

// The per-step messages (pose, tf, frames) are built by hand: they go out
// 100 times a second from the estimator's thread, and nlohmann's ordered
// objects cost several times more (measured: --speed 0 replay with a client
// on every channel). Doubles use std::to_chars' shortest round-trip form, so
// a client parses back exactly the estimator's double.
void put(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::isfinite(v) ? v : 0.0);  // JSON has no NaN
  out.append(buf, r.ptr);
}
void put(std::string& out, std::int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
void put_time(std::string& out, std::uint64_t t_ns) {
  out += R"({"sec":)";
  put(out, static_cast<std::int64_t>(t_ns / 1000000000u));
  out += R"(,"nsec":)";
  put(out, static_cast<std::int64_t>(t_ns % 1000000000u));
  out += '}';
}
void put_xyz0(std::string& out, double x, double y) {
  out += R"({"x":)";
  put(out, x);
  out += R"(,"y":)";
  put(out, y);
  out += R"(,"z":0})";
}
void put_yaw_quaternion(std::string& out, double phi_rad) {
  out += R"({"x":0,"y":0,"z":)";
  put(out, std::sin(phi_rad / 2));
  out += R"(,"w":)";
  put(out, std::cos(phi_rad / 2));
  out += '}';
}

// Names come from devices and files: never let invalid UTF-8 throw.
std::string dump(const ojson& j) { return j.dump(-1, ' ', false, ojson::error_handler_t::replace); }

const char* frame_kind_name(FrameKind kind) {
  switch (kind) {
    case FrameKind::motion: return "motion";
    case FrameKind::dropped: return "dropped";
    case FrameKind::device_added: return "added";
    case FrameKind::device_removed: return "removed";
  }
  return "motion";
}

}  // namespace

const std::vector<ServerChannel>& channel_specs() {
  static const std::vector<ServerChannel> specs{
      {static_cast<std::uint32_t>(Channel::pose), "/odomice/pose", "foxglove.PoseInFrame", kPoseSchema},
      {static_cast<std::uint32_t>(Channel::tf), "/tf", "foxglove.FrameTransform", kTransformSchema},
      {static_cast<std::uint32_t>(Channel::health), "/odomice/health", "odomice.MouseHealth", kHealthSchema},
      {static_cast<std::uint32_t>(Channel::frames), "/odomice/frames", "odomice.RawFrames", kFramesSchema},
      {static_cast<std::uint32_t>(Channel::stats), "/odomice/stats", "odomice.ServerStats", kStatsSchema},
  };
  return specs;
}

std::uint64_t log_time_ns(std::int64_t t_us) noexcept {
  return t_us <= 0 ? 0u : static_cast<std::uint64_t>(t_us) * 1000u;
}

std::string encode_pose(const Step& step) {
  std::string out;
  out.reserve(192);
  out += R"({"timestamp":)";
  put_time(out, log_time_ns_from_s(step.t_s));
  out += R"(,"frame_id":"world","pose":{"position":)";
  put_xyz0(out, step.pose.x_m, step.pose.y_m);
  out += R"(,"orientation":)";
  put_yaw_quaternion(out, step.pose.phi_rad);
  out += "}}";
  return out;
}

std::string encode_transform(const Step& step) {
  std::string out;
  out.reserve(192);
  out += R"({"timestamp":)";
  put_time(out, log_time_ns_from_s(step.t_s));
  out += R"(,"parent_frame_id":"world","child_frame_id":"robot","translation":)";
  put_xyz0(out, step.pose.x_m, step.pose.y_m);
  out += R"(,"rotation":)";
  put_yaw_quaternion(out, step.pose.phi_rad);
  out += '}';
  return out;
}

std::string encode_health(const Step& step, const std::vector<MouseLabel>& mice,
                          const std::vector<std::uint64_t>& dropped_count) {
  ojson j = ojson::object();
  j["timestamp"] = time_json(log_time_ns_from_s(step.t_s));
  ojson list = ojson::array();
  for (std::size_t i = 0; i < mice.size(); ++i) {
    ojson m = ojson::object();
    m["index"] = i;
    m["name"] = mice[i].name;
    m["port"] = mice[i].port;
    m["status"] = i < step.health.size() ? to_string(step.health[i]) : "ok";
    const double residual = i < step.residual_m.size() ? step.residual_m[i] : 0.0;
    m["residual_m"] = std::isfinite(residual) ? residual : 0.0;  // JSON has no NaN
    m["outlier"] = i < step.outlier.size() && step.outlier[i] != 0;
    m["dropped_count"] = i < dropped_count.size() ? dropped_count[i] : 0u;
    list.push_back(std::move(m));
  }
  j["mice"] = std::move(list);
  return dump(j);
}

std::string encode_frames(std::int64_t t_us, const std::vector<DeviceInfo>& devices,
                          const Frame* frames, std::size_t count) {
  // The device list (names, ports: any bytes) goes through nlohmann for
  // escaping; the frames, only numbers and fixed words, by hand.
  ojson list = ojson::array();
  for (std::size_t i = 0; i < devices.size(); ++i) {
    ojson d = ojson::object();
    d["index"] = i;
    d["name"] = devices[i].name;
    d["port"] = devices[i].port;
    d["node"] = devices[i].node;
    list.push_back(std::move(d));
  }
  std::string out;
  out.reserve(128 + 64 * devices.size() + 64 * count);
  out += R"({"timestamp":)";
  put_time(out, log_time_ns(t_us));
  out += R"(,"devices":)";
  out += dump(list);
  out += R"(,"frames":[)";
  for (std::size_t i = 0; i < count; ++i) {
    const Frame& f = frames[i];
    if (i > 0) out += ',';
    out += R"({"t_us":)";
    put(out, f.t_us);
    out += R"(,"device":)";
    put(out, static_cast<std::int64_t>(f.device));
    out += R"(,"kind":")";
    out += frame_kind_name(f.kind);
    out += R"(","dx":)";
    put(out, static_cast<std::int64_t>(f.dx));
    out += R"(,"dy":)";
    put(out, static_cast<std::int64_t>(f.dy));
    out += '}';
  }
  out += "]}";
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
