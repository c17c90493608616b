// SPDX-License-Identifier: MIT
#include "zstd_compressor.hpp"

#include <zstd.h>

namespace odomice {

struct ZstdCompressor::Impl {
  ZSTD_CCtx* cctx = nullptr;
  int level = 1;
  ~Impl() { ZSTD_freeCCtx(cctx); }
};

ZstdCompressor::ZstdCompressor(int level) : impl_(std::make_unique<Impl>()) {
  impl_->level = level;
}
ZstdCompressor::ZstdCompressor(ZstdCompressor&&) noexcept = default;
ZstdCompressor& ZstdCompressor::operator=(ZstdCompressor&&) noexcept = default;
ZstdCompressor::~ZstdCompressor() = default;

std::string ZstdCompressor::compress(std::string_view in, std::string& out) {
  Impl& z = *impl_;
  if (!z.cctx) {
    z.cctx = ZSTD_createCCtx();
    if (!z.cctx) return "cannot create a zstd context (out of memory)";
    const std::size_t r = ZSTD_CCtx_setParameter(z.cctx, ZSTD_c_compressionLevel, z.level);
    if (ZSTD_isError(r)) return ZSTD_getErrorName(r);
  }
  // ZSTD_compressBound: room for the worst case, so one call always finishes
  // the frame (with the content size in its header, which readers use).
  out.resize(ZSTD_compressBound(in.size()));
  const std::size_t n = ZSTD_compress2(z.cctx, out.data(), out.size(), in.data(), in.size());
  if (ZSTD_isError(n)) {
    out.clear();
    return ZSTD_getErrorName(n);
  }
  out.resize(n);
  return {};
}

}  // namespace odomice
