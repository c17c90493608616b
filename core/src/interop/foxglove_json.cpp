// SPDX-License-Identifier: MIT
// The channel messages' builders (odomice/foxglove_json.hpp); the schema
// texts are in foxglove_schemas.cpp.
#include "odomice/foxglove_json.hpp"

#include <charconv>
#include <cmath>

namespace odomice::foxglove {
namespace {

void append_int(std::string& out, std::int64_t v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  out.append(buf, end);
}

void append_uint(std::string& out, std::uint64_t v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  out.append(buf, end);
}

void append_timestamp(std::string& out, std::uint64_t t_ns) {
  out += R"("timestamp":{"sec":)";
  append_int(out, static_cast<std::int64_t>(t_ns / 1'000'000'000u));
  out += R"(,"nsec":)";
  append_int(out, static_cast<std::int64_t>(t_ns % 1'000'000'000u));
  out += '}';
}

void append_xyz(std::string& out, double x, double y, double z) {
  out += R"({"x":)";
  append_json_number(out, x);
  out += R"(,"y":)";
  append_json_number(out, y);
  out += R"(,"z":)";
  append_json_number(out, z);
  out += '}';
}

// A planar heading as a quaternion about z: (0, 0, sin(φ/2), cos(φ/2)).
void append_yaw_quaternion(std::string& out, double phi_rad) {
  out += R"({"x":0,"y":0,"z":)";
  append_json_number(out, std::sin(phi_rad / 2));
  out += R"(,"w":)";
  append_json_number(out, std::cos(phi_rad / 2));
  out += '}';
}

// The start of a mouse's or a device's entry: {"index":i,"name":…,"port":…
void append_entry_head(std::string& out, std::size_t index, std::string_view name,
                       std::string_view port) {
  out += R"({"index":)";
  append_int(out, static_cast<std::int64_t>(index));
  out += R"(,"name":)";
  append_json_string(out, name);
  out += R"(,"port":)";
  append_json_string(out, port);
}

}  // namespace

std::string_view frame_kind_name(FrameKind kind) noexcept {
  switch (kind) {
    case FrameKind::motion: return kKindMotion;
    case FrameKind::dropped: return kKindDropped;
    case FrameKind::device_added: return kKindAdded;
    case FrameKind::device_removed: return kKindRemoved;
  }
  return kKindMotion;
}

std::optional<FrameKind> frame_kind_from_name(std::string_view name) noexcept {
  if (name == kKindMotion) return FrameKind::motion;
  if (name == kKindDropped) return FrameKind::dropped;
  if (name == kKindAdded) return FrameKind::device_added;
  if (name == kKindRemoved) return FrameKind::device_removed;
  return std::nullopt;
}

std::string mouse_pose_topic(std::size_t mouse_index) {
  return "/odomice/mice/" + std::to_string(mouse_index) + "/pose";
}

std::uint64_t to_ns(double t_s) noexcept {
  if (!(t_s > 0.0)) return 0;
  return static_cast<std::uint64_t>(std::llround(t_s * 1e6)) * 1000u;
}

std::uint64_t us_to_ns(std::int64_t t_us) noexcept {
  return t_us > 0 ? static_cast<std::uint64_t>(t_us) * 1000u : 0;
}

void append_json_number(std::string& out, double v) {
  if (!std::isfinite(v)) v = 0.0;  // JSON has no NaN
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round trip
  (void)ec;
  out.append(buf, end);
}

namespace {

// Length of the valid UTF-8 sequence starting at s[i] (0: invalid).
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c == 0xE0) n = 3, lo = 0xA0;
  else if (c == 0xED) n = 3, hi = 0x9F;  // no surrogates
  else if (c >= 0xE1 && c <= 0xEF) n = 3;
  else if (c == 0xF0) n = 4, lo = 0x90;
  else if (c == 0xF4) n = 4, hi = 0x8F;
  else if (c >= 0xF1 && c <= 0xF3) n = 4;
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return 0;
  }
  return n;
}

}  // namespace

void append_json_string(std::string& out, std::string_view s) {
  out += '"';
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          static constexpr char kHex[] = "0123456789abcdef";
          out += "\\u00";
          out += kHex[c >> 4];
          out += kHex[c & 0xF];
        } else if (c < 0x80) {
          out += ch;
        } else if (const std::size_t n = utf8_length(s, i); n > 0) {
          out.append(s.substr(i, n));
          i += n - 1;
        } else {
          out += "\xEF\xBF\xBD";  // U+FFFD for a byte that is not UTF-8
        }
    }
  }
  out += '"';
}

void append_pose_in_frame(std::string& out, std::uint64_t t_ns, const Pose2& pose,
                          std::string_view frame_id) {
  out += '{';
  append_timestamp(out, t_ns);
  out += R"(,"frame_id":)";
  append_json_string(out, frame_id);
  out += R"(,"pose":{"position":)";
  append_xyz(out, pose.x_m, pose.y_m, 0.0);
  out += R"(,"orientation":)";
  append_yaw_quaternion(out, pose.phi_rad);
  out += "}}";
}

void append_frame_transform(std::string& out, std::uint64_t t_ns, const Pose2& pose,
                            std::string_view parent, std::string_view child) {
  out += '{';
  append_timestamp(out, t_ns);
  out += R"(,"parent_frame_id":)";
  append_json_string(out, parent);
  out += R"(,"child_frame_id":)";
  append_json_string(out, child);
  out += R"(,"translation":)";
  append_xyz(out, pose.x_m, pose.y_m, 0.0);
  out += R"(,"rotation":)";
  append_yaw_quaternion(out, pose.phi_rad);
  out += '}';
}

void append_mouse_health(std::string& out, std::uint64_t t_ns, const Step& step,
                         std::span<const MouseLabel> mice,
                         std::span<const std::uint64_t> dropped_counts) {
  append_mouse_health(out, t_ns, step, mice, dropped_counts, step.corrected);
}

void append_mouse_health(std::string& out, std::uint64_t t_ns, const Step& step,
                         std::span<const MouseLabel> mice,
                         std::span<const std::uint64_t> dropped_counts, bool corrected) {
  out += '{';
  append_timestamp(out, t_ns);
  out += R"(,"mice":[)";
  for (std::size_t i = 0; i < mice.size(); ++i) {
    if (i) out += ',';
    append_entry_head(out, i, mice[i].name, mice[i].port);
    const MouseHealth health = i < step.health.size() ? step.health[i] : MouseHealth::ok;
    out += R"(,"status":")";
    out += to_string(health);
    out += R"(","residual_m":)";
    append_json_number(out, i < step.residual_m.size() ? step.residual_m[i] : 0.0);
    out += R"(,"outlier":)";
    out += (i < step.outlier.size() && step.outlier[i]) ? "true" : "false";
    out += R"(,"dropped_count":)";
    append_int(out, static_cast<std::int64_t>(i < dropped_counts.size() ? dropped_counts[i] : 0));
    // Appended after the fields of before (a client that reads by key, or
    // a strict one comparing prefixes, sees the old message unchanged).
    out += R"(,"reason":)";
    append_json_string(out, explain(health));
    out += R"(,"sensor_speed_mps":)";
    append_json_number(out, i < step.sensor_speed_mps.size() ? step.sensor_speed_mps[i] : 0.0);
    out += R"(,"max_speed_mps":)";
    append_json_number(out, mice[i].max_speed_mps);
    out += '}';
  }
  out += R"(],"coasted":)";
  out += step.coasted ? "true" : "false";
  out += R"(,"corrected":)";
  out += corrected ? "true}" : "false}";
}

void append_raw_frames(std::string& out, std::uint64_t t_ns, std::span<const DeviceInfo> devices,
                       std::span<const Frame> frames) {
  out += '{';
  append_timestamp(out, t_ns);
  out += R"(,"devices":[)";
  for (std::size_t i = 0; i < devices.size(); ++i) {
    if (i) out += ',';
    append_entry_head(out, i, devices[i].name, devices[i].port);
    out += R"(,"node":)";
    append_json_string(out, devices[i].node);
    out += '}';
  }
  out += R"(],"frames":[)";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& f = frames[i];
    if (i) out += ',';
    out += R"({"t_us":)";
    append_int(out, f.t_us);
    out += R"(,"device":)";
    append_int(out, f.device);
    out += R"(,"kind":")";
    out += frame_kind_name(f.kind);
    out += R"(","dx":)";
    append_int(out, f.dx);
    out += R"(,"dy":)";
    append_int(out, f.dy);
    out += '}';
  }
  out += "]}";
}

void append_server_stats(std::string& out, std::uint64_t t_ns,
                         std::span<const ClientQueueStats> clients) {
  out += '{';
  append_timestamp(out, t_ns);
  out += R"(,"clients":[)";
  for (std::size_t i = 0; i < clients.size(); ++i) {
    if (i) out += ',';
    out += R"({"id":)";
    append_uint(out, clients[i].id);
    out += R"(,"queued":)";
    append_uint(out, clients[i].queued);
    out += R"(,"dropped_messages":)";
    append_uint(out, clients[i].dropped_messages);
    out += '}';
  }
  out += "]}";
}

std::string subscribe_message(std::uint32_t subscription_id, std::uint32_t channel_id) {
  // Keys in the order odomice-gui has always sent them (Qt's sorted keys).
  std::string out = R"({"op":"subscribe","subscriptions":[{"channelId":)";
  append_uint(out, channel_id);
  out += R"(,"id":)";
  append_uint(out, subscription_id);
  out += "}]}";
  return out;
}

}  // namespace odomice::foxglove
