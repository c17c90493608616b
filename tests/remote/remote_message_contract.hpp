// SPDX-License-Identifier: MIT
// remote_message_contract.hpp — what every caller of parse_client_message
// relies on, checked for one input. Shared by the fuzz target
// (tests/fuzz/fuzz_remote_message.cpp, which aborts on a violation) and the
// unit test that replays the corpus and the crash reproducers.
#pragma once

#include <string>
#include <string_view>

#include "odomice/remote/client_message.hpp"

namespace odomice::remote::testing {

// Empty when the contract holds, else what broke.
inline std::string check_client_message_contract(std::string_view data, MessageType type) {
  const auto parsed = parse_client_message(data, type);
  if (!parsed) {
    const std::string& m = parsed.error().message;
    if (m.empty()) return "empty error message";
    if (m.size() > 200) return "error message longer than 200 characters: " + m.substr(0, 80);
    for (char c : m) {
      const auto u = static_cast<unsigned char>(c);
      // One line of printable ASCII: status replies must be valid UTF-8.
      if (u < 0x20 || u >= 0x7f) return "error message with a control or non-ASCII byte";
    }
    if (data.size() > kMaxClientMessageBytes && parsed.error().code != Errc::invalid_argument)
      return "an oversized message was not refused for its size";
    return {};
  }
  if (data.size() > kMaxClientMessageBytes) return "an oversized message was accepted";
  const ClientMessage& msg = *parsed;
  switch (msg.kind) {
    case ClientMessage::Kind::subscribe:
      if (msg.op != "subscribe" || !msg.subscription_ids.empty()) return "inconsistent subscribe";
      if (msg.subscriptions.size() > kMaxSubscriptionsPerMessage) return "too many subscriptions";
      if (type != MessageType::text) return "a binary message parsed as subscribe";
      break;
    case ClientMessage::Kind::unsubscribe:
      if (msg.op != "unsubscribe" || !msg.subscriptions.empty()) return "inconsistent unsubscribe";
      if (msg.subscription_ids.size() > kMaxSubscriptionsPerMessage) return "too many subscription ids";
      if (type != MessageType::text) return "a binary message parsed as unsubscribe";
      break;
    case ClientMessage::Kind::refused:
      if (msg.op.empty() || msg.op.size() > 40) return "refused op with a bad name";
      if (!msg.subscriptions.empty() || !msg.subscription_ids.empty()) return "refused op with payload";
      break;
  }
  // The same bytes must give the same answer (pure function).
  const auto again = parse_client_message(data, type);
  if (!again || again->kind != msg.kind || again->subscriptions.size() != msg.subscriptions.size())
    return "not deterministic";
  return {};
}

}  // namespace odomice::remote::testing
