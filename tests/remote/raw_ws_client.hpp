// SPDX-License-Identifier: MIT
// raw_ws_client.hpp — a minimal hand-made WebSocket client for the tests
// that need what no well-behaved client does: stop reading its socket
// (a stalled viewer, with a tiny receive buffer so the stall shows at once)
// or send binary garbage. Blocking POSIX sockets; test code only.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>

class RawWsClient {
 public:
  RawWsClient() = default;
  ~RawWsClient() {
    if (fd_ >= 0) ::close(fd_);
  }
  RawWsClient(const RawWsClient&) = delete;
  RawWsClient& operator=(const RawWsClient&) = delete;

  // Connects to 127.0.0.1:port (receive buffer `rcvbuf_bytes` when > 0, set
  // before connect so the TCP window is small from the start) and performs
  // the opening handshake offering foxglove.websocket.v1. Reads the
  // handshake byte by byte, so nothing after it is consumed.
  bool connect_and_handshake(std::uint16_t port, int rcvbuf_bytes, std::string* error) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) return fail(error, "socket");
    if (rcvbuf_bytes > 0) ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf_bytes, sizeof rcvbuf_bytes);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) return fail(error, "connect");
    const std::string request =
        "GET / HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
        "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
        "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";
    if (!write_all(request.data(), request.size())) return fail(error, "send handshake");
    std::string response;
    while (response.size() < 8192 && response.find("\r\n\r\n") == std::string::npos) {
      char c = 0;
      if (!read_exact(&c, 1, 5000)) return fail(error, "read handshake");
      response += c;
    }
    if (response.rfind("HTTP/1.1 101", 0) != 0) {
      if (error) *error = "handshake refused: " + response.substr(0, response.find('\r'));
      return false;
    }
    return true;
  }

  // Sends one masked frame (clients must mask). opcode 0x1 text, 0x2 binary.
  bool send_frame(std::uint8_t opcode, const std::string& payload) {
    std::string frame;
    frame.push_back(static_cast<char>(0x80 | opcode));
    const std::uint8_t mask[4] = {0x12, 0x34, 0x56, 0x78};
    if (payload.size() < 126) {
      frame.push_back(static_cast<char>(0x80 | payload.size()));
    } else if (payload.size() < 65536) {
      frame.push_back(static_cast<char>(0x80 | 126));
      frame.push_back(static_cast<char>(payload.size() >> 8));
      frame.push_back(static_cast<char>(payload.size() & 0xff));
    } else {
      frame.push_back(static_cast<char>(0x80 | 127));
      for (int i = 7; i >= 0; --i) frame.push_back(static_cast<char>((payload.size() >> (8 * i)) & 0xff));
    }
    frame.append(reinterpret_cast<const char*>(mask), 4);
    for (std::size_t i = 0; i < payload.size(); ++i)
      frame.push_back(static_cast<char>(payload[i] ^ static_cast<char>(mask[i % 4])));
    return write_all(frame.data(), frame.size());
  }

  struct Frame {
    std::uint8_t opcode = 0;
    std::string payload;
  };
  // Reads one (unmasked, unfragmented) server frame; false on EOF/timeout.
  bool read_frame(Frame& out, int timeout_ms) {
    unsigned char head[2];
    if (!read_exact(reinterpret_cast<char*>(head), 2, timeout_ms)) return false;
    out.opcode = head[0] & 0x0f;
    std::uint64_t length = head[1] & 0x7f;
    if (length == 126 || length == 127) {
      unsigned char ext[8];
      const int n = length == 126 ? 2 : 8;
      if (!read_exact(reinterpret_cast<char*>(ext), n, timeout_ms)) return false;
      length = 0;
      for (int i = 0; i < n; ++i) length = (length << 8) | ext[i];
    }
    if (length > (64u << 20)) return false;
    out.payload.assign(length, '\0');
    return length == 0 || read_exact(out.payload.data(), length, timeout_ms);
  }

 private:
  static bool fail(std::string* error, const char* what) {
    if (error) *error = std::string(what) + ": " + std::strerror(errno);
    return false;
  }
  bool write_all(const char* data, std::size_t size) {
    while (size > 0) {
      const ssize_t n = ::send(fd_, data, size, MSG_NOSIGNAL);
      if (n <= 0) return false;
      data += n;
      size -= static_cast<std::size_t>(n);
    }
    return true;
  }
  bool read_exact(char* data, std::size_t size, int timeout_ms) {
    while (size > 0) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, timeout_ms) <= 0) return false;
      const ssize_t n = ::recv(fd_, data, size, 0);
      if (n <= 0) return false;
      data += n;
      size -= static_cast<std::size_t>(n);
    }
    return true;
  }

  int fd_ = -1;
};
