// SPDX-License-Identifier: MIT
// odomice/remote/foxglove_server.hpp — a subscribe-only Foxglove WebSocket server.
//
// Speaks `foxglove.websocket.v1` (docs/remote-protocol.md) over websocketpp
// on its own network thread. On connect a client gets serverInfo (no
// capabilities) and the advertised channels; it may subscribe / unsubscribe.
// Everything else a client sends (publishing, services, parameters, garbage,
// messages over max_client_message_bytes) is answered with a `status`
// message and changes nothing; binary garbage closes that connection only.
//
// Threading: publish() is called from the producer (the estimator's thread)
// and never waits on the network: it copies the message into each
// subscribed client's bounded queue (drop oldest when full, counted per
// client) and wakes the network thread. The network thread hands queued
// messages to the socket only while less than kMaxSocketBacklogBytes are
// buffered for it, so a stalled client's backlog stays bounded.
//
// This header is C++17 on purpose: the websocketpp 0.8 translation unit
// behind it does not compile as C++20.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/foxglove_protocol.hpp"

namespace odomice::remote {

struct ServerChannel {
  std::uint32_t id = 0;
  std::string_view topic;
  std::string_view schema_name;  // e.g. "foxglove.PoseInFrame"
  std::string_view schema;       // JSON Schema text (schemaEncoding "jsonschema", encoding "json")
};

// Close reasons (code 1001, going away) of stop(): docs/remote-protocol.md.
inline constexpr std::string_view kServerStoppingReason = foxglove::kServerStoppingReason;
inline constexpr std::string_view kReplayFinishedReason = foxglove::kReplayFinishedReason;

struct ServerOptions {
  std::string host = "127.0.0.1";  // loopback unless asked
  std::uint16_t port = 8765;       // 0: any free port (see FoxgloveServer::port())
  std::string name = "odomice";    // serverInfo name
  std::size_t queue_messages = 1024;               // per client, drop oldest beyond
  std::size_t max_client_message_bytes = 64 * 1024;  // larger client messages are refused
  std::vector<std::pair<std::string, std::string>> metadata;  // serverInfo metadata
  std::size_t max_clients = 32;  // connected at once; more are refused (HTTP 503)
};

// Disconnected clients whose statistics are kept (oldest forgotten first),
// so a viewer reconnecting all day long does not grow the server.
inline constexpr std::size_t kKeptClosedClients = 256;

// Bytes buffered in websocketpp for one client before the server stops
// handing it more (the rest waits in the bounded queue).
inline constexpr std::size_t kMaxSocketBacklogBytes = 256 * 1024;

struct ClientStats {
  std::uint32_t id = 0;
  std::string remote;                  // peer address
  std::size_t queued = 0;              // messages waiting in its queue now
  std::uint64_t sent_messages = 0;     // handed to the socket
  std::uint64_t dropped_messages = 0;  // dropped because its queue was full
  std::uint64_t status_messages = 0;   // status replies to bad client messages
  bool connected = true;
};

class FoxgloveServer {
 public:
  // Binds, listens and starts the network thread. Errors (address in use,
  // bad address) are one line naming the address.
  static Result<std::unique_ptr<FoxgloveServer>> start(const ServerOptions& options,
                                                       std::vector<ServerChannel> channels);
  ~FoxgloveServer();  // stop() with no drain
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  std::uint16_t port() const noexcept;  // the bound port

  // Thread-safe, never blocks on the network. `payload` is the message's JSON.
  void publish(std::uint32_t channel_id, std::uint64_t log_time_ns, std::string_view payload);

  // True when some client subscribed to the channel (lets the caller skip encoding).
  bool has_subscribers(std::uint32_t channel_id) const noexcept;
  // Clients that hold at least one subscription now.
  std::size_t subscribed_clients() const;

  // Connected clients and the last kKeptClosedClients disconnected ones, by id.
  std::vector<ClientStats> client_stats() const;

  // Waits up to `drain` for the queues to empty, closes the connections
  // (going away, with `close_reason`: kReplayFinishedReason tells a viewer
  // the stream ended rather than dropped) and joins the network thread.
  // Idempotent.
  void stop(std::chrono::milliseconds drain = std::chrono::milliseconds(0),
            std::string_view close_reason = kServerStoppingReason);

 private:
  struct Impl;
  explicit FoxgloveServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace odomice::remote
