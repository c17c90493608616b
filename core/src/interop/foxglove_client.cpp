// SPDX-License-Identifier: MIT
// The client side's framing of the Foxglove WebSocket protocol: binary
// message data and the `advertise` lookup (odomice/foxglove_decode.hpp).
#include <nlohmann/json.hpp>

#include "odomice/foxglove_decode.hpp"
#include "odomice/foxglove_protocol.hpp"

namespace odomice::foxglove {
namespace {

// An advertise of a few channels with their schemas is a few KiB.
constexpr std::size_t kMaxAdvertiseBytes = 1u << 20;

std::uint64_t read_le(std::string_view bytes, std::size_t at, std::size_t count) {
  std::uint64_t v = 0;
  for (std::size_t i = count; i-- > 0;) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

}  // namespace

std::optional<MessageData> decode_message_data(std::string_view binary) noexcept {
  if (binary.size() < kMessageDataHeaderBytes ||
      static_cast<unsigned char>(binary[0]) != kMessageDataOpcode)
    return std::nullopt;
  MessageData m;
  m.subscription_id = static_cast<std::uint32_t>(read_le(binary, 1, 4));
  m.log_time_ns = read_le(binary, 5, 8);
  m.payload = binary.substr(kMessageDataHeaderBytes);
  return m;
}

std::optional<std::uint32_t> advertised_channel_id(std::string_view text, std::string_view topic) {
  if (text.size() > kMaxAdvertiseBytes) return std::nullopt;
  const auto msg = nlohmann::json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (!msg.is_object()) return std::nullopt;  // also a parse failure (discarded)
  const auto op = msg.find("op");
  if (op == msg.end() || !op->is_string() || op->get_ref<const std::string&>() != "advertise")
    return std::nullopt;
  const auto channels = msg.find("channels");
  if (channels == msg.end() || !channels->is_array()) return std::nullopt;
  for (const auto& c : *channels) {
    if (!c.is_object()) continue;
    const auto t = c.find("topic");
    const auto id = c.find("id");
    if (t == c.end() || !t->is_string() || t->get_ref<const std::string&>() != topic) continue;
    if (id == c.end() || !id->is_number_unsigned()) continue;
    const auto v = id->get<std::uint64_t>();
    if (v > 0xFFFF'FFFFu) continue;
    return static_cast<std::uint32_t>(v);
  }
  return std::nullopt;
}

}  // namespace odomice::foxglove
