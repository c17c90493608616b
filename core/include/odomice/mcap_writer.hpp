// SPDX-License-Identifier: MIT
// odomice/mcap_writer.hpp — a small writer of MCAP files (mcap.dev, format major version 0).
//
// MCAP is the robotics ecosystem's log container: Foxglove, Lichtblick and
// AdvantageScope open it. No MCAP library is packaged in Debian 12, so this is
// written by hand from the specification; the interop test reads our files
// back with the independent @mcap/core reader (tests/interop/).
//
// Layout written (every record the spec's indexed readers need, nothing else):
//   Magic Header  Schema* Channel*  (Chunk MessageIndex*)*  DataEnd
//   Summary: Schema* Channel* Statistics ChunkIndex*
//   SummaryOffset*  Footer  Magic
// Chunks are zstd-compressed (compression "zstd", the mcap C++ writer's
// default; McapCompression::none writes "" for debugging), closed once
// their uncompressed records reach chunk_size_bytes, so memory stays bounded
// by about two chunks whatever the run's length. Message indexes and the
// summary stay uncompressed, as the spec has them. Schema and Channel records
// go to the data section when added (before any message on them) and are
// repeated in the summary. CRC-32 (IEEE, as zlib's) is filled in where the
// spec has one: each chunk's uncompressed records, the data section (DataEnd)
// and the summary (Footer).
//
// Messages on one channel must come in non-decreasing log time (the message
// index of a chunk is then sorted, as readers expect); channels may
// interleave freely. Times are nanoseconds on the caller's clock.
//
// Errors: the writer never throws; a failed write makes every later call a
// no-op and finish() returns the first error. A file writer writes to a
// temporary file beside `path` and renames it on finish(): a failed or
// abandoned export never leaves a half-written file under the final name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "odomice/error.hpp"

namespace odomice {

// Where the bytes go. Returns false when the write failed.
using McapSink = std::function<bool(const std::uint8_t* data, std::size_t size)>;

enum class McapCompression {
  zstd,  // Chunk.compression "zstd": our JSON chunks shrink ~8x
  none,  // "": the records readable in a hex dump
};

struct McapWriterOptions {
  // 1 MiB of uncompressed records per chunk, @mcap/core's McapWriter default
  // (the C++ writer's is 768 KiB): a reader seeking by time decompresses
  // about this much to reach a message, and the writer holds about this much.
  std::size_t chunk_size_bytes = 1024 * 1024;
  McapCompression compression = McapCompression::zstd;
  // zstd's level. 1, its fastest regular one, is also the smallest on our
  // JSON: a 26 s run of 4 mice is 1.57 MB at 1 and 1.69 MB at 3 (zstd's and
  // the mcap C++ writer's default).
  int zstd_level = 1;
  std::string profile;              // Header.profile: "" (no well-known profile)
  std::string library = "odomice";  // Header.library
};

// CRC-32 (IEEE 802.3, reflected, init and final xor 0xFFFFFFFF) as MCAP uses.
// `crc` is a previous result to continue from (0 to start).
std::uint32_t mcap_crc32(const void* data, std::size_t size, std::uint32_t crc = 0) noexcept;

class McapWriter {
 public:
  // Writes to `sink`; `name` names the output in error messages.
  McapWriter(McapSink sink, std::string name, McapWriterOptions options = {});
  // Writes to a temporary file beside `path`, renamed to `path` by finish().
  static Result<McapWriter> create_file(const std::string& path, McapWriterOptions options = {});

  McapWriter(McapWriter&&) noexcept;
  McapWriter& operator=(McapWriter&&) noexcept;
  ~McapWriter();  // without finish(): a file writer removes its temporary file

  // Schema ids start at 1 (0 means "no schema" in MCAP). `encoding` e.g. "jsonschema".
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  // Channel ids start at 1. `message_encoding` e.g. "json".
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic,
                            std::string_view message_encoding,
                            const std::map<std::string, std::string>& metadata = {});

  // Sequence numbers count per channel from 0.
  void write_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                     std::uint64_t publish_time_ns, std::string_view data);

  // Closes the last chunk, writes DataEnd, the summary and the footer;
  // a file writer then fsyncs and renames. Returns the first error.
  Status finish();

  bool failed() const noexcept;
  std::uint64_t message_count() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace odomice
