// SPDX-License-Identifier: MIT
// parse_client_message: one client WebSocket message → what to do with it.
// See odomice/remote/client_message.hpp for the contract.
#include "odomice/remote/client_message.hpp"

#include <array>
#include <limits>

#include <nlohmann/json.hpp>

namespace odomice::remote {
namespace {

using nlohmann::json;

// Client operations of foxglove.websocket.v1 that a subscribe-only server
// does not grant (the spec's client messages other than (un)subscribe).
constexpr std::array<std::string_view, 9> kRefusedOps{
    "advertise",          "unadvertise",          "getParameters",
    "setParameters",      "subscribeParameterUpdates", "unsubscribeParameterUpdates",
    "subscribeConnectionGraph", "unsubscribeConnectionGraph", "fetchAsset"};

// At most 40 printable ASCII characters of client input, for error messages
// (the status reply must be valid UTF-8 and one line whatever was sent).
std::string quote(std::string_view text) {
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (text.size() > 40) out += "...";
  return out + "'";
}

Error bad(std::string message) { return Error{Errc::parse_error, std::move(message)}; }

// A JSON number that is an integer in [0, 2^32).
bool get_u32(const json& value, std::uint32_t& out) {
  if (!value.is_number_integer()) return false;  // also rejects 1.5 and true
  if (value.is_number_unsigned()) {
    const auto v = value.get<json::number_unsigned_t>();
    if (v > std::numeric_limits<std::uint32_t>::max()) return false;
    out = static_cast<std::uint32_t>(v);
    return true;
  }
  const auto v = value.get<json::number_integer_t>();
  if (v < 0 || v > static_cast<json::number_integer_t>(std::numeric_limits<std::uint32_t>::max()))
    return false;
  out = static_cast<std::uint32_t>(v);
  return true;
}

Result<ClientMessage> parse_subscribe(const json& message) {
  const auto it = message.find("subscriptions");
  if (it == message.end() || !it->is_array())
    return bad("subscribe: expected \"subscriptions\": an array of {\"id\", \"channelId\"}");
  if (it->size() > kMaxSubscriptionsPerMessage)
    return bad("subscribe: more than " + std::to_string(kMaxSubscriptionsPerMessage) +
               " subscriptions in one message");
  ClientMessage out;
  out.kind = ClientMessage::Kind::subscribe;
  out.op = "subscribe";
  out.subscriptions.reserve(it->size());
  std::size_t index = 0;
  for (const json& entry : *it) {
    Subscription s;
    const std::string where = "subscribe: subscriptions[" + std::to_string(index++) + "]";
    if (!entry.is_object()) return bad(where + ": expected an object {\"id\", \"channelId\"}");
    const auto id = entry.find("id");
    if (id == entry.end() || !get_u32(*id, s.id))
      return bad(where + ".id: expected an integer in [0, 4294967295]");
    const auto channel = entry.find("channelId");
    if (channel == entry.end() || !get_u32(*channel, s.channel_id))
      return bad(where + ".channelId: expected an integer in [0, 4294967295]");
    out.subscriptions.push_back(s);
  }
  return out;
}

Result<ClientMessage> parse_unsubscribe(const json& message) {
  const auto it = message.find("subscriptionIds");
  if (it == message.end() || !it->is_array())
    return bad("unsubscribe: expected \"subscriptionIds\": an array of integers");
  if (it->size() > kMaxSubscriptionsPerMessage)
    return bad("unsubscribe: more than " + std::to_string(kMaxSubscriptionsPerMessage) +
               " subscription ids in one message");
  ClientMessage out;
  out.kind = ClientMessage::Kind::unsubscribe;
  out.op = "unsubscribe";
  out.subscription_ids.reserve(it->size());
  std::size_t index = 0;
  for (const json& entry : *it) {
    std::uint32_t id = 0;
    if (!get_u32(entry, id))
      return bad("unsubscribe: subscriptionIds[" + std::to_string(index) +
                 "]: expected an integer in [0, 4294967295]");
    ++index;
    out.subscription_ids.push_back(id);
  }
  return out;
}

Result<ClientMessage> parse_binary(std::string_view data) {
  if (data.empty()) return bad("empty binary message");
  const auto opcode = static_cast<unsigned char>(data[0]);
  ClientMessage out;
  out.kind = ClientMessage::Kind::refused;
  // Client binary opcodes of foxglove.websocket.v1: 0x01 message data
  // (publishing on a client channel), 0x02 service call request.
  if (opcode == 0x01) {
    out.op = "clientMessageData";
    return out;
  }
  if (opcode == 0x02) {
    out.op = "serviceCallRequest";
    return out;
  }
  return Error{Errc::unsupported, "unknown binary opcode 0x" +
                                      std::string(1, "0123456789abcdef"[opcode >> 4]) +
                                      std::string(1, "0123456789abcdef"[opcode & 15])};
}

}  // namespace

Result<ClientMessage> parse_client_message(std::string_view data, MessageType type,
                                           std::size_t max_bytes) {
  if (data.size() > max_bytes)
    return Error{Errc::invalid_argument, "message of " + std::to_string(data.size()) +
                                             " bytes exceeds the limit of " +
                                             std::to_string(max_bytes) + " bytes"};
  if (type == MessageType::binary) return parse_binary(data);

  const json message = json::parse(data.begin(), data.end(), nullptr, /*allow_exceptions=*/false);
  if (message.is_discarded()) return bad("not valid JSON");
  if (!message.is_object()) return bad("expected a JSON object with an \"op\" field");
  const auto op_it = message.find("op");
  if (op_it == message.end() || !op_it->is_string())
    return bad("expected an \"op\" field holding a string");
  const std::string& op = op_it->get_ref<const std::string&>();
  if (op == "subscribe") return parse_subscribe(message);
  if (op == "unsubscribe") return parse_unsubscribe(message);
  for (std::string_view refused : kRefusedOps) {
    if (op == refused) {
      ClientMessage out;
      out.kind = ClientMessage::Kind::refused;
      out.op = op;
      return out;
    }
  }
  return Error{Errc::unsupported, "unknown op " + quote(op)};
}

}  // namespace odomice::remote
