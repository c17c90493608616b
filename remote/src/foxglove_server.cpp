// SPDX-License-Identifier: MIT
// FoxgloveServer over websocketpp + standalone asio (Debian's packages).
//
// Compiled as C++17 (remote/CMakeLists.txt): websocketpp 0.8 does not build
// as C++20. Everything websocketpp touches runs on the one network thread;
// other threads only lock `mutex_` and post() to it.
#ifndef ASIO_STANDALONE
#define ASIO_STANDALONE  // also set by remote/CMakeLists.txt
#endif
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "odomice/remote/foxglove_server.hpp"

#include <atomic>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "odomice/log.hpp"
#include "odomice/remote/client_message.hpp"

namespace odomice::remote {
namespace {

using WsServer = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
using json = nlohmann::ordered_json;

// A string literal's view: NUL-terminated.
constexpr const char* kSubprotocol = foxglove::kSubprotocol.data();
// websocketpp's own cap: a client message beyond it closes the connection
// (1009). Below it, messages over ServerOptions::max_client_message_bytes
// get a status reply and the connection stays.
constexpr std::size_t kHardMessageCapBytes = 1024 * 1024;
// How often the network thread retries a client whose socket backlog is full.
constexpr auto kRetryPeriod = std::chrono::milliseconds(2);

enum StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

struct Queued {
  std::uint32_t subscription_id;
  std::uint64_t log_time_ns;
  std::shared_ptr<const std::string> payload;
};

struct Client {
  ClientStats stats;
  Hdl hdl;
  std::map<std::uint32_t, std::uint32_t> subscriptions;  // subscription id -> channel id
  std::deque<Queued> queue;
  std::size_t socket_backlog_bytes = 0;
};

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

void put_le(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

}  // namespace

struct FoxgloveServer::Impl {
  ServerOptions options;
  std::vector<ServerChannel> channels;
  std::unique_ptr<std::atomic<int>[]> subscribers;  // per channel id <= max_channel_id
  std::uint32_t max_channel_id = 0;
  std::uint16_t bound_port = 0;

  WsServer ws;
  std::thread thread;
  std::unique_ptr<asio::steady_timer> retry_timer;
  bool retry_armed = false;  // network thread only
  std::atomic<bool> flush_pending{false};
  std::atomic<bool> stopped{false};

  mutable std::mutex mutex;
  std::map<std::uint32_t, Client> clients;  // every client seen, by id
  std::map<Hdl, std::uint32_t, std::owner_less<Hdl>> by_hdl;
  std::deque<std::uint32_t> closed_ids;  // disconnected clients still in `clients`, oldest first
  std::uint32_t next_client_id = 1;
  std::string session_id;

  bool channel_known(std::uint32_t id) const {
    for (const auto& c : channels)
      if (c.id == id) return true;
    return false;
  }

  // --- network thread ------------------------------------------------------

  void send_text(Hdl hdl, const std::string& text) {
    websocketpp::lib::error_code ec;
    ws.send(hdl, text, websocketpp::frame::opcode::text, ec);
  }

  void send_status(Hdl hdl, std::uint32_t client_id, int level, const std::string& message) {
    json j = json::object();
    j["op"] = "status";
    j["level"] = level;
    j["message"] = message;
    send_text(hdl, dump(j));
    std::lock_guard<std::mutex> lock(mutex);
    auto it = clients.find(client_id);
    if (it != clients.end()) ++it->second.stats.status_messages;
  }

  bool validate(Hdl hdl) {
    websocketpp::lib::error_code ec;
    auto con = ws.get_con_from_hdl(hdl, ec);
    if (ec) return false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (by_hdl.size() >= options.max_clients) {
        con->set_status(websocketpp::http::status_code::service_unavailable,
                        "odomice: too many viewers (" + std::to_string(options.max_clients) + ")");
        return false;
      }
    }
    for (const std::string& p : con->get_requested_subprotocols()) {
      if (p == kSubprotocol) {
        con->select_subprotocol(kSubprotocol, ec);
        return !ec;
      }
    }
    con->set_status(websocketpp::http::status_code::bad_request,
                    std::string("odomice serves the subprotocol ") + kSubprotocol);
    return false;
  }

  void on_http(Hdl hdl) {
    websocketpp::lib::error_code ec;
    auto con = ws.get_con_from_hdl(hdl, ec);
    if (ec) return;
    con->set_status(websocketpp::http::status_code::ok);
    con->append_header("Content-Type", "text/plain; charset=utf-8");
    con->set_body(std::string("odomice: a Foxglove WebSocket server (") + kSubprotocol +
                  "). Open it in Foxglove, Lichtblick or odomice-gui.\n");
  }

  void on_open(Hdl hdl) {
    websocketpp::lib::error_code ec;
    auto con = ws.get_con_from_hdl(hdl, ec);
    if (ec) return;
    std::uint32_t id = 0;
    {
      std::lock_guard<std::mutex> lock(mutex);
      id = next_client_id++;
      Client& c = clients[id];
      c.stats.id = id;
      c.stats.remote = con->get_remote_endpoint();
      c.hdl = hdl;
      by_hdl[hdl] = id;
    }
    json info = json::object();
    info["op"] = "serverInfo";
    info["name"] = options.name;
    info["capabilities"] = json::array();
    info["supportedEncodings"] = json::array();
    json metadata = json::object();
    for (const auto& [key, value] : options.metadata) metadata[key] = value;
    info["metadata"] = std::move(metadata);
    info["sessionId"] = session_id;
    send_text(hdl, dump(info));

    json advertise = json::object();
    advertise["op"] = "advertise";
    json list = json::array();
    for (const ServerChannel& c : channels) {
      json ch = json::object();
      ch["id"] = c.id;
      ch["topic"] = std::string(c.topic);
      ch["encoding"] = "json";
      ch["schemaName"] = std::string(c.schema_name);
      ch["schema"] = std::string(c.schema);
      ch["schemaEncoding"] = "jsonschema";
      list.push_back(std::move(ch));
    }
    advertise["channels"] = std::move(list);
    send_text(hdl, dump(advertise));
  }

  void on_close(Hdl hdl) {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = by_hdl.find(hdl);
    if (it == by_hdl.end()) return;
    Client& c = clients[it->second];
    for (const auto& [sub, channel] : c.subscriptions) subscribers[channel]--;
    c.subscriptions.clear();
    c.queue.clear();
    c.socket_backlog_bytes = 0;
    c.stats.connected = false;
    c.stats.queued = 0;
    by_hdl.erase(it);
    closed_ids.push_back(c.stats.id);
    if (closed_ids.size() > kKeptClosedClients) {
      clients.erase(closed_ids.front());
      closed_ids.pop_front();
    }
  }

  void on_message(Hdl hdl, WsServer::message_ptr msg) {
    std::uint32_t id = 0;
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto it = by_hdl.find(hdl);
      if (it == by_hdl.end()) return;
      id = it->second;
    }
    const bool binary = msg->get_opcode() != websocketpp::frame::opcode::text;
    auto parsed = parse_client_message(msg->get_payload(),
                                       binary ? MessageType::binary : MessageType::text,
                                       options.max_client_message_bytes);
    if (!parsed) {
      const Error& e = parsed.error();
      const bool unknown_op = e.code == Errc::unsupported && !binary;
      send_status(hdl, id, unknown_op ? kWarning : kError, e.message);
      if (binary && e.code == Errc::unsupported) {
        websocketpp::lib::error_code ec;
        ws.close(hdl, websocketpp::close::status::unsupported_data, "unknown binary opcode", ec);
      }
      return;
    }
    const ClientMessage& m = *parsed;
    switch (m.kind) {
      case ClientMessage::Kind::refused:
        send_status(hdl, id, kError, m.op + " is not supported: this server is subscribe-only");
        return;
      case ClientMessage::Kind::subscribe:
        for (const Subscription& s : m.subscriptions) {
          std::string problem;
          int level = kWarning;
          {
            std::lock_guard<std::mutex> lock(mutex);
            Client& c = clients[id];
            if (c.subscriptions.count(s.id)) {
              problem = "subscribe: subscription id " + std::to_string(s.id) + " is already in use";
              level = kError;
            } else if (!channel_known(s.channel_id)) {
              problem = "subscribe: channel " + std::to_string(s.channel_id) + " is not advertised";
            } else {
              c.subscriptions[s.id] = s.channel_id;
              subscribers[s.channel_id]++;
            }
          }
          if (!problem.empty()) send_status(hdl, id, level, problem);
        }
        return;
      case ClientMessage::Kind::unsubscribe:
        for (std::uint32_t sub : m.subscription_ids) {
          bool found = false;
          {
            std::lock_guard<std::mutex> lock(mutex);
            Client& c = clients[id];
            auto it = c.subscriptions.find(sub);
            if (it != c.subscriptions.end()) {
              subscribers[it->second]--;
              c.subscriptions.erase(it);
              // Messages already queued for it are no longer wanted.
              std::deque<Queued> kept;
              for (auto& q : c.queue)
                if (q.subscription_id != sub) kept.push_back(std::move(q));
              c.queue.swap(kept);
              c.stats.queued = c.queue.size();
              found = true;
            }
          }
          if (!found)
            send_status(hdl, id, kWarning,
                        "unsubscribe: no subscription with id " + std::to_string(sub));
        }
        return;
    }
  }

  // Hands queued messages to the sockets while their backlog allows.
  void flush() {
    flush_pending = false;
    bool backlogged = false;
    std::vector<std::pair<Hdl, std::string>> out;
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (auto& [hdl, id] : by_hdl) {
        Client& c = clients[id];
        websocketpp::lib::error_code ec;
        auto con = ws.get_con_from_hdl(hdl, ec);
        if (ec) continue;
        std::size_t backlog = con->get_buffered_amount();
        while (!c.queue.empty() && backlog < kMaxSocketBacklogBytes) {
          Queued q = std::move(c.queue.front());
          c.queue.pop_front();
          std::string frame;
          frame.reserve(foxglove::kMessageDataHeaderBytes + q.payload->size());
          frame.push_back(static_cast<char>(foxglove::kMessageDataOpcode));
          put_le(frame, q.subscription_id, 4);
          put_le(frame, q.log_time_ns, 8);
          frame += *q.payload;
          backlog += frame.size();
          ++c.stats.sent_messages;
          out.emplace_back(hdl, std::move(frame));
        }
        c.stats.queued = c.queue.size();
        c.socket_backlog_bytes = backlog;
        if (!c.queue.empty() || backlog > 0) backlogged = true;
      }
    }
    for (auto& [hdl, frame] : out) {
      websocketpp::lib::error_code ec;
      ws.send(hdl, frame, websocketpp::frame::opcode::binary, ec);
    }
    if (backlogged && !retry_armed) {
      retry_armed = true;
      retry_timer->expires_after(kRetryPeriod);
      retry_timer->async_wait([this](const asio::error_code& ec) {
        retry_armed = false;
        if (!ec && !stopped) flush();
      });
    }
  }

  void close_all(const std::string& reason) {
    websocketpp::lib::error_code ec;
    ws.stop_listening(ec);
    std::vector<Hdl> hdls;
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (auto& [hdl, id] : by_hdl) hdls.push_back(hdl);
    }
    for (Hdl& h : hdls) ws.close(h, websocketpp::close::status::going_away, reason, ec);
  }
};

Result<std::unique_ptr<FoxgloveServer>> FoxgloveServer::start(const ServerOptions& options,
                                                              std::vector<ServerChannel> channels) {
  auto impl = std::make_unique<Impl>();
  Impl& s = *impl;
  s.options = options;
  s.channels = std::move(channels);
  for (const auto& c : s.channels) s.max_channel_id = std::max(s.max_channel_id, c.id);
  s.subscribers = std::make_unique<std::atomic<int>[]>(s.max_channel_id + 1);
  for (std::uint32_t i = 0; i <= s.max_channel_id; ++i) s.subscribers[i] = 0;
  s.session_id = std::to_string(
      std::chrono::duration_cast<std::chrono::milliseconds>(
          std::chrono::system_clock::now().time_since_epoch()).count());

  const std::string where = options.host + ":" + std::to_string(options.port);
  asio::error_code aec;
  const auto address = asio::ip::make_address(options.host, aec);
  if (aec)
    return Error{Errc::invalid_argument, where + ": not an IP address (" + aec.message() + ")"};

  websocketpp::lib::error_code ec;
  s.ws.clear_access_channels(websocketpp::log::alevel::all);
  s.ws.clear_error_channels(websocketpp::log::elevel::all);
  s.ws.init_asio(ec);
  if (ec) return Error{Errc::io_error, where + ": cannot start the network loop: " + ec.message()};
  s.ws.set_reuse_addr(true);  // restart at once after a stop (TIME_WAIT); a live listener still conflicts
  s.ws.set_max_message_size(kHardMessageCapBytes);
  s.ws.set_validate_handler([&s](Hdl h) { return s.validate(h); });
  s.ws.set_http_handler([&s](Hdl h) { s.on_http(h); });
  s.ws.set_open_handler([&s](Hdl h) { s.on_open(h); });
  s.ws.set_close_handler([&s](Hdl h) { s.on_close(h); });
  s.ws.set_fail_handler([&s](Hdl h) { s.on_close(h); });
  s.ws.set_message_handler([&s](Hdl h, WsServer::message_ptr m) { s.on_message(h, std::move(m)); });

  s.ws.listen(asio::ip::tcp::endpoint(address, options.port), ec);
  if (ec) return Error{Errc::io_error, where + ": cannot listen: " + ec.message()};
  const auto local = s.ws.get_local_endpoint(aec);
  if (aec) return Error{Errc::io_error, where + ": cannot read the bound port: " + aec.message()};
  s.bound_port = local.port();
  s.ws.start_accept(ec);
  if (ec) return Error{Errc::io_error, where + ": cannot accept connections: " + ec.message()};
  s.retry_timer = std::make_unique<asio::steady_timer>(s.ws.get_io_service());
  s.thread = std::thread([&s] {
    // A handler that throws (bad_alloc) must not take the robot down silently.
    for (;;) {
      try {
        s.ws.run();
        return;
      } catch (const std::exception& e) {
        log_warning(std::string("remote: network loop: ") + e.what());
      }
    }
  });
  return std::unique_ptr<FoxgloveServer>(new FoxgloveServer(std::move(impl)));
}

FoxgloveServer::FoxgloveServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

FoxgloveServer::~FoxgloveServer() { stop(); }

std::uint16_t FoxgloveServer::port() const noexcept { return impl_->bound_port; }

bool FoxgloveServer::has_subscribers(std::uint32_t channel_id) const noexcept {
  return channel_id <= impl_->max_channel_id && impl_->subscribers[channel_id].load() > 0;
}

std::size_t FoxgloveServer::subscribed_clients() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::size_t n = 0;
  for (const auto& [id, c] : impl_->clients)
    if (c.stats.connected && !c.subscriptions.empty()) ++n;
  return n;
}

void FoxgloveServer::publish(std::uint32_t channel_id, std::uint64_t log_time_ns,
                             std::string_view payload) {
  Impl& s = *impl_;
  if (s.stopped || !has_subscribers(channel_id)) return;
  auto shared = std::make_shared<const std::string>(payload);
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    for (auto& [hdl, id] : s.by_hdl) {
      Client& c = s.clients[id];
      for (const auto& [sub, channel] : c.subscriptions) {
        if (channel != channel_id) continue;
        if (c.queue.size() >= s.options.queue_messages) {
          c.queue.pop_front();  // drop oldest: the newest pose is what a viewer wants
          ++c.stats.dropped_messages;
        }
        c.queue.push_back(Queued{sub, log_time_ns, shared});
      }
      c.stats.queued = c.queue.size();
    }
  }
  if (!s.flush_pending.exchange(true)) asio::post(s.ws.get_io_service(), [&s] { s.flush(); });
}

std::vector<ClientStats> FoxgloveServer::client_stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<ClientStats> out;
  for (const auto& [id, c] : impl_->clients) out.push_back(c.stats);
  return out;
}

void FoxgloveServer::stop(std::chrono::milliseconds drain, std::string_view close_reason) {
  Impl& s = *impl_;
  if (s.stopped.exchange(true)) return;
  using clock = std::chrono::steady_clock;
  // Let the clients that read their socket receive what is queued for them.
  const auto drain_end = clock::now() + drain;
  while (clock::now() < drain_end) {
    bool pending = false;
    {
      std::lock_guard<std::mutex> lock(s.mutex);
      for (const auto& [hdl, id] : s.by_hdl) {
        const Client& c = s.clients[id];
        if (!c.queue.empty() || c.socket_backlog_bytes > 0) pending = true;
      }
    }
    if (!pending) break;
    asio::post(s.ws.get_io_service(), [&s] { s.flush(); });  // refreshes the backlogs
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  asio::post(s.ws.get_io_service(), [&s, reason = std::string(close_reason)] { s.close_all(reason); });
  // A client that reads answers the close at once; a stalled one never will.
  const auto close_end = clock::now() + std::chrono::milliseconds(500);
  while (clock::now() < close_end) {
    {
      std::lock_guard<std::mutex> lock(s.mutex);
      if (s.by_hdl.empty()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  s.ws.stop();
  if (s.thread.joinable()) s.thread.join();
  std::lock_guard<std::mutex> lock(s.mutex);
  for (auto& [id, c] : s.clients) {
    if (c.stats.connected) c.stats.queued = c.queue.size();
  }
}

}  // namespace odomice::remote
