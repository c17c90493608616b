// SPDX-License-Identifier: MIT
// ps2_mouse.cpp — 3-byte PS/2 packets from mousedev (ps2_mouse.hpp).
#include "odomice/ps2_mouse.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "odomice/device_discovery.hpp"
#include "odomice/stream_clock.hpp"

namespace odomice {
namespace {

constexpr std::uint8_t kAlwaysOne = 0x08;
constexpr std::uint8_t kXSign = 0x10;
constexpr std::uint8_t kYSign = 0x20;
constexpr std::uint8_t kXOverflow = 0x40;
constexpr std::uint8_t kYOverflow = 0x80;
constexpr int kReadTimeoutMs = 50;

}  // namespace

void Ps2Parser::feed(std::span<const std::uint8_t> bytes, std::vector<Ps2Packet>& out) {
  for (const std::uint8_t b : bytes) {
    if (have_ == 0 && (b & kAlwaysOne) == 0) {
      ++skipped_;  // not a first byte: we are out of sync
      continue;
    }
    pending_[have_++] = b;
    if (have_ < 3) continue;
    have_ = 0;
    const std::uint8_t head = pending_[0];
    Ps2Packet p;
    p.buttons = head & 0x07;
    p.overflow = (head & (kXOverflow | kYOverflow)) != 0;
    // 9-bit two's complement: the sign bit lives in the first byte.
    const int dx = static_cast<int>(pending_[1]) - ((head & kXSign) ? 256 : 0);
    const int dy_up = static_cast<int>(pending_[2]) - ((head & kYSign) ? 256 : 0);
    p.rel_x = dx;
    p.rel_y = -dy_up;  // PS/2 Y grows away from the user, REL_Y toward them
    out.push_back(p);
  }
}

Result<std::unique_ptr<Ps2Source>> Ps2Source::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return input_node_error(path, errno, "open");
  DeviceInfo info;
  info.node = path;
  info.name = "PS/2 emulation " + path;
  return std::unique_ptr<Ps2Source>(new Ps2Source(fd, std::move(info)));
}

std::unique_ptr<Ps2Source> Ps2Source::from_fd(int fd, DeviceInfo info) {
  return std::unique_ptr<Ps2Source>(new Ps2Source(fd, std::move(info)));
}

Ps2Source::~Ps2Source() {
  if (fd_ >= 0) ::close(fd_);
}

Result<std::size_t> Ps2Source::read(std::span<Frame> out) {
  if (next_ == pending_.size() && !ended_) {
    pending_.clear();
    next_ = 0;
    pollfd p{fd_, POLLIN, 0};
    const int n = ::poll(&p, 1, kReadTimeoutMs);
    if (n < 0 && errno != EINTR)
      return Error{Errc::io_error, info_.node + ": poll failed: " + std::strerror(errno)};
    if (n > 0) {
      std::uint8_t buf[3 * 256];
      const ssize_t got = ::read(fd_, buf, sizeof buf);
      // One stamp per read(): mousedev gives no event times.
      const std::int64_t t = std::max(monotonic_now_us(), last_t_us_);
      last_t_us_ = t;
      if (got > 0) {
        std::vector<Ps2Packet> packets;
        parser_.feed(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(got)), packets);
        for (const Ps2Packet& pk : packets) {
          if (pk.overflow)
            pending_.push_back(Frame{t, 0, FrameKind::dropped, 0, 0});
          else if (pk.rel_x != 0 || pk.rel_y != 0)
            pending_.push_back(Frame{t, 0, FrameKind::motion, pk.rel_x, pk.rel_y});
        }
      } else if (got == 0 || errno == ENODEV) {
        pending_.push_back(Frame{t, 0, FrameKind::device_removed, 0, 0});
        ended_ = true;
      } else if (errno != EAGAIN && errno != EINTR) {
        return input_node_error(info_.node, errno, "read");
      }
    }
  }
  std::size_t n = 0;
  while (n < out.size() && next_ < pending_.size()) out[n++] = pending_[next_++];
  return n;
}

}  // namespace odomice
