// SPDX-License-Identifier: MIT
// odomice/ps2_mouse.hpp — the kernel's PS/2 emulation (/dev/input/mouseN), a fallback.
//
// The paper read its mice this way: mousedev sends 3-byte PS/2 packets
// unless a client negotiates ImPS/2 (we never do). Byte 0: buttons (bits
// 0–2), always-one (bit 3), X/Y sign (bits 4/5), X/Y overflow (bits 6/7);
// bytes 1 and 2: the low 8 bits of the 9-bit two's-complement dx, dy. PS/2 Y
// grows away from the user, evdev REL_Y toward the user, so REL_Y = −dy.
// A first byte without bit 3 means we lost sync: bytes are skipped until
// one has it (counted). An overflow packet carries no usable motion and
// becomes a FrameKind::dropped marker.
//
// mousedev has no kernel timestamps: frames are stamped with
// CLOCK_MONOTONIC when read, so time alignment across mice is coarser than
// with evdev. Prefer LiveSource; use this when evdev is not available.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"
#include "odomice/source.hpp"

namespace odomice {

struct Ps2Packet {
  std::uint8_t buttons = 0;  // bit 0 left, 1 right, 2 middle
  std::int32_t rel_x = 0;    // evdev convention: > 0 to the mouse's right
  std::int32_t rel_y = 0;    // evdev convention: > 0 toward the mouse's tail
  bool overflow = false;     // X or Y overflowed: rel_x / rel_y are meaningless

  friend bool operator==(const Ps2Packet&, const Ps2Packet&) = default;
};

// Splits a byte stream into packets; keeps a partial packet across calls.
class Ps2Parser {
 public:
  void feed(std::span<const std::uint8_t> bytes, std::vector<Ps2Packet>& out);
  std::uint64_t skipped_bytes() const { return skipped_; }

 private:
  std::uint8_t pending_[3] = {};
  int have_ = 0;
  std::uint64_t skipped_ = 0;
};

// One PS/2-emulation mouse as a Source. End of file or ENODEV gives a
// device_removed marker, then at_end(). read() waits up to 50 ms for data.
class Ps2Source final : public Source {
 public:
  // Opens e.g. /dev/input/mouse0 (permission_denied as for evdev nodes).
  static Result<std::unique_ptr<Ps2Source>> open(const std::string& path);
  // Takes ownership of a readable fd (a pipe in tests); `info` describes it.
  static std::unique_ptr<Ps2Source> from_fd(int fd, DeviceInfo info);
  ~Ps2Source() override;

  std::vector<DeviceInfo> devices() const override { return {info_}; }
  Result<std::size_t> read(std::span<Frame> out) override;
  bool at_end() const override { return ended_ && next_ == pending_.size(); }
  std::string description() const override { return "PS/2 mouse " + info_.node; }

  const Ps2Parser& parser() const { return parser_; }

 private:
  Ps2Source(int fd, DeviceInfo info) : fd_(fd), info_(std::move(info)) {}
  int fd_ = -1;
  DeviceInfo info_;
  Ps2Parser parser_;
  std::vector<Frame> pending_;  // parsed, not yet returned
  std::size_t next_ = 0;
  bool ended_ = false;
  std::int64_t last_t_us_ = 0;
};

}  // namespace odomice
