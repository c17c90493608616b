// SPDX-License-Identifier: MIT
// One zstd compression context, reused for every chunk of an MCAP file so
// its tables are allocated once, not per chunk. Internal to the core:
// libzstd stays out of the installed headers (odomice::core links it
// privately).
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace odomice {

class ZstdCompressor {
 public:
  explicit ZstdCompressor(int level);
  ZstdCompressor(ZstdCompressor&&) noexcept;
  ZstdCompressor& operator=(ZstdCompressor&&) noexcept;
  ~ZstdCompressor();

  // One complete zstd frame of `in` into `out` (replaced; its capacity is
  // kept for the next chunk). Returns "" or libzstd's reason for failing.
  std::string compress(std::string_view in, std::string& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace odomice
