// SPDX-License-Identifier: MIT
// odomice/frame_log.hpp — FrameLog: every frame a replay has read, kept in memory (12 bytes each),
// so a backward seek resumes from an estimator checkpoint and re-reads the
// frames from here instead of re-opening and re-parsing the source from its
// start (a 30-min 4 × 1 kHz recording: 7.0 M frames, 84 MB here vs 1.7 GB
// of text). Random access by position; appending is O(1), in chunks of
// 65 536 frames allocated whole (no doubling: at most one chunk unused).
//
// Packing: per 65 536 frames a base time; each frame stores its offset from
// it (µs, 32 bits), dx/dy as 16 bits, device and kind as 8 bits. A frame
// that does not fit (counts beyond ±32767, > 71 min after its chunk's first
// frame — so the rest of a chunk after such a gap —, a device >= 255) is
// kept whole (24 B) in a side table.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "odomice/frame.hpp"

namespace odomice {

class FrameLog {
 public:
  // Past this many frames the log stops growing (full() is true; seeking
  // back then re-opens the source): 32 M frames = 384 MB, 2.2 h at 4 kHz.
  static constexpr std::size_t kMaxFrames = std::size_t(32) << 20;

  void append(const Frame& frame);
  std::size_t size() const { return size_; }
  bool full() const { return full_; }
  Frame at(std::size_t i) const;
  std::size_t bytes() const;

 private:
  struct Packed {
    std::uint32_t t_offset_us;  // or, for kind kEscaped, the index into escaped_
    std::int16_t dx, dy;
    std::uint8_t device, kind;
  };
  static constexpr std::uint8_t kEscaped = 0xFF;
  static constexpr unsigned kChunkBits = 16;

  static constexpr std::size_t kChunkFrames = std::size_t(1) << kChunkBits;
  std::vector<std::vector<Packed>> chunks_;
  std::vector<std::int64_t> chunk_base_us_;
  std::size_t size_ = 0;
  std::vector<Frame> escaped_;
  bool full_ = false;
};

}  // namespace odomice
