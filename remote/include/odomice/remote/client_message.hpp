// SPDX-License-Identifier: MIT
// odomice/remote/client_message.hpp — what a Foxglove client may say to us.
//
// A pure function (no server state, no I/O) from one WebSocket message to
// what the server should do with it; the fuzz target
// tests/fuzz/fuzz_remote_message.cpp exercises exactly this.
//
//  - text {"op":"subscribe","subscriptions":[{"id":u32,"channelId":u32},...]}
//    and {"op":"unsubscribe","subscriptionIds":[u32,...]}: the only requests
//    this server grants.
//  - the other operations of foxglove.websocket.v1 (client advertise /
//    unadvertise, parameters, connection graph, assets, and the binary
//    client message data 0x01 and service call 0x02): Kind::refused — the
//    server answers with a status message (this server is subscribe-only).
//  - anything else is an Error: parse_error (not JSON, not an object,
//    missing / mistyped field, id out of u32 range, empty binary message),
//    unsupported (an op this protocol does not have, unknown binary opcode),
//    invalid_argument (over max_bytes). Messages are one line, at most
//    ~200 characters, quoting at most 40 printable ASCII characters of the
//    input.
// Bounds: the size check comes first, so no allocation is sized from a
// message beyond max_bytes; at most kMaxSubscriptionsPerMessage entries.
//
// C++17 on purpose: the websocketpp translation unit includes it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "odomice/error.hpp"

namespace odomice::remote {

inline constexpr std::size_t kMaxClientMessageBytes = 64 * 1024;
inline constexpr std::size_t kMaxSubscriptionsPerMessage = 1024;

enum class MessageType { text, binary };

struct Subscription {
  std::uint32_t id = 0;
  std::uint32_t channel_id = 0;
};

struct ClientMessage {
  enum class Kind { subscribe, unsubscribe, refused };
  Kind kind = Kind::refused;
  std::string op;                           // "subscribe", ..., or the refused op's name
  std::vector<Subscription> subscriptions;  // subscribe
  std::vector<std::uint32_t> subscription_ids;  // unsubscribe
};

Result<ClientMessage> parse_client_message(std::string_view data,
                                           MessageType type = MessageType::text,
                                           std::size_t max_bytes = kMaxClientMessageBytes);

}  // namespace odomice::remote
