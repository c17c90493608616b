// SPDX-License-Identifier: MIT
// MCAP writer, hand-written from the specification (mcap.dev/spec): Debian 12
// packages no MCAP library. Record layouts are commented where they are built.
#include "odomice/mcap_writer.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <vector>

#include "zstd_compressor.hpp"

namespace odomice {
namespace {

constexpr std::array<std::uint8_t, 8> kMagic{0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

constexpr std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}
constexpr auto kCrcTable = make_crc_table();

// Little-endian primitives of the spec: integers, String = uint32 length +
// UTF-8 bytes, Map/Array = uint32 byte length + entries.
struct Bytes {
  std::string b;
  void u8(std::uint8_t v) { b.push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void str(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    b.append(s);
  }
  void raw(std::string_view s) { b.append(s); }
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  }
};

// <opcode><uint64 content length><content>
void append_record(std::string& out, std::uint8_t opcode, std::string_view content) {
  Bytes r;
  r.u8(opcode);
  r.u64(content.size());
  out += r.b;
  out.append(content);
}

struct SchemaRec {
  std::uint16_t id;
  std::string content;  // the record's content, kept to repeat it in the summary
};

struct ChunkIndexRec {
  std::uint64_t start_ns, end_ns, chunk_offset, chunk_length;
  std::vector<std::pair<std::uint16_t, std::uint64_t>> message_index_offsets;
  std::uint64_t message_index_length;
  std::string_view compression;  // a literal: "" or "zstd"
  std::uint64_t compressed_size, uncompressed_size;
};

// Chunk.compression as the spec names it.
std::string_view compression_name(McapCompression c) {
  return c == McapCompression::zstd ? "zstd" : "";
}

struct FileTarget {
  std::string path, tmp;
  std::FILE* file = nullptr;
};

}  // namespace

std::uint32_t mcap_crc32(const void* data, std::size_t size, std::uint32_t crc) noexcept {
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::uint32_t c = ~crc;
  for (std::size_t i = 0; i < size; ++i) c = kCrcTable[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  return ~c;
}

struct McapWriter::Impl {
  McapSink sink;
  std::string name;
  McapWriterOptions options;
  std::unique_ptr<FileTarget> file;  // set for create_file()

  Error error;
  bool failed = false;
  bool started = false;
  bool finished = false;

  std::string pending;       // bytes not yet handed to the sink
  std::uint64_t position = 0;  // file offset of the end of `pending`
  std::uint32_t crc = 0;     // running CRC of the current section (data, then summary)

  std::vector<SchemaRec> schemas, channels;
  std::vector<std::uint32_t> sequence;  // per channel id
  std::vector<std::uint64_t> channel_counts;
  std::vector<ChunkIndexRec> chunk_indexes;

  // The open chunk: its records uncompressed, and the buffer they are
  // compressed into when it closes (both keep their capacity, ~1 chunk each).
  std::string chunk;
  std::string compressed;
  std::unique_ptr<ZstdCompressor> zstd;  // made on the first zstd chunk
  std::uint64_t chunk_start_ns = 0, chunk_end_ns = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index;

  std::uint64_t message_count = 0;
  std::uint64_t start_ns = 0, end_ns = 0;

  void fail(Errc code, std::string message) {
    if (failed) return;
    failed = true;
    error = Error{code, std::move(message)};
  }

  void emit(std::string_view bytes) {
    crc = mcap_crc32(bytes.data(), bytes.size(), crc);
    pending.append(bytes);
    position += bytes.size();
    if (pending.size() >= 256 * 1024) flush();
  }

  void flush() {
    if (failed || pending.empty()) return;
    if (!sink(reinterpret_cast<const std::uint8_t*>(pending.data()), pending.size()))
      fail(Errc::io_error, name + ": write failed: " + std::strerror(errno));
    pending.clear();
  }

  void start() {
    if (started) return;
    started = true;
    emit(std::string_view(reinterpret_cast<const char*>(kMagic.data()), kMagic.size()));
    Bytes h;  // Header: profile String, library String
    h.str(options.profile);
    h.str(options.library);
    std::string rec;
    append_record(rec, kHeader, h.b);
    emit(rec);
  }

  void close_chunk() {
    if (chunk.empty() || failed) return;
    const std::uint64_t chunk_offset = position;
    // The records as stored: compressed as a whole (one zstd frame per
    // chunk, what readers decompress in one call), or as they are.
    std::string_view records = chunk;
    if (options.compression == McapCompression::zstd) {
      if (!zstd) zstd = std::make_unique<ZstdCompressor>(options.zstd_level);
      if (std::string why = zstd->compress(chunk, compressed); !why.empty())
        return fail(Errc::internal, name + ": zstd compression failed: " + why);
      records = compressed;
    }
    const std::string_view compression = compression_name(options.compression);
    // Chunk: message_start_time, message_end_time, uncompressed_size,
    // uncompressed_crc (of the records before compression), compression
    // String, records (uint64 length + the stored bytes).
    Bytes c;
    c.u64(chunk_start_ns);
    c.u64(chunk_end_ns);
    c.u64(chunk.size());
    c.u32(mcap_crc32(chunk.data(), chunk.size()));
    c.str(compression);
    c.u64(records.size());
    std::string rec;
    Bytes head;
    head.u8(kChunk);
    head.u64(c.b.size() + records.size());
    emit(head.b);
    emit(c.b);
    emit(records);
    const std::uint64_t chunk_length = position - chunk_offset;

    // One MessageIndex per channel of the chunk: channel_id, Array of
    // (log_time, offset of the Message record in the chunk's records).
    ChunkIndexRec index{chunk_start_ns, chunk_end_ns, chunk_offset,   chunk_length, {}, 0,
                        compression,    records.size(), chunk.size()};
    const std::uint64_t index_start = position;
    for (auto& [channel, entries] : chunk_index) {
      std::stable_sort(entries.begin(), entries.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      Bytes m;
      m.u16(channel);
      m.u32(static_cast<std::uint32_t>(entries.size() * 16));
      for (const auto& [t, off] : entries) {
        m.u64(t);
        m.u64(off);
      }
      index.message_index_offsets.emplace_back(channel, position);
      rec.clear();
      append_record(rec, kMessageIndex, m.b);
      emit(rec);
    }
    index.message_index_length = position - index_start;
    chunk_indexes.push_back(std::move(index));
    chunk.clear();
    chunk_index.clear();
  }

  void finish_file() {
    FileTarget& f = *file;
    const auto io_fail = [&](const char* what) {
      const int err = errno;
      std::fclose(f.file);
      f.file = nullptr;
      ::unlink(f.tmp.c_str());
      fail(Errc::io_error, f.path + ": " + what + ": " + std::strerror(err));
    };
    if (std::fflush(f.file) != 0) return io_fail("write failed");
    if (::fchmod(fileno(f.file), 0644) != 0) return io_fail("chmod failed");
    if (::fsync(fileno(f.file)) != 0) return io_fail("fsync failed");
    if (std::fclose(f.file) != 0) {
      f.file = nullptr;
      const int err = errno;
      ::unlink(f.tmp.c_str());
      return fail(Errc::io_error, f.path + ": close failed: " + std::strerror(err));
    }
    f.file = nullptr;
    if (::rename(f.tmp.c_str(), f.path.c_str()) != 0) {
      const int err = errno;
      ::unlink(f.tmp.c_str());
      fail(Errc::io_error, f.path + ": rename failed: " + std::strerror(err));
    }
  }

  ~Impl() {
    if (file && file->file) {
      std::fclose(file->file);
      ::unlink(file->tmp.c_str());
    }
  }
};

McapWriter::McapWriter(McapSink sink, std::string name, McapWriterOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->sink = std::move(sink);
  impl_->name = std::move(name);
  impl_->options = std::move(options);
  impl_->sequence.push_back(0);  // channel ids start at 1
  impl_->channel_counts.push_back(0);
}

Result<McapWriter> McapWriter::create_file(const std::string& path, McapWriterOptions options) {
  // Same directory as the target, so rename() stays on one filesystem and is atomic.
  auto target = std::make_unique<FileTarget>();
  target->path = path;
  target->tmp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(target->tmp.data());
  if (fd < 0)
    return Error{Errc::io_error,
                 path + ": cannot create a temporary file beside it: " + std::strerror(errno)};
  target->file = ::fdopen(fd, "wb");
  if (!target->file) {
    const int err = errno;
    ::close(fd);
    ::unlink(target->tmp.c_str());
    return Error{Errc::io_error, path + ": cannot open for writing: " + std::strerror(err)};
  }
  std::FILE* out = target->file;
  McapWriter writer(
      [out](const std::uint8_t* data, std::size_t size) {
        return std::fwrite(data, 1, size, out) == size;
      },
      path, std::move(options));
  writer.impl_->file = std::move(target);
  return writer;
}

McapWriter::McapWriter(McapWriter&&) noexcept = default;
McapWriter& McapWriter::operator=(McapWriter&&) noexcept = default;
McapWriter::~McapWriter() = default;

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding,
                                     std::string_view data) {
  Impl& w = *impl_;
  w.start();
  const auto id = static_cast<std::uint16_t>(w.schemas.size() + 1);
  // Schema: id uint16, name String, encoding String, data (uint32 length + bytes).
  Bytes s;
  s.u16(id);
  s.str(name);
  s.str(encoding);
  s.str(data);
  std::string rec;
  append_record(rec, kSchema, s.b);
  w.emit(rec);
  w.schemas.push_back({id, std::move(s.b)});
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic,
                                      std::string_view message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  Impl& w = *impl_;
  w.start();
  const auto id = static_cast<std::uint16_t>(w.channels.size() + 1);
  // Channel: id uint16, schema_id uint16, topic String, message_encoding
  // String, metadata Map<String, String>.
  Bytes c;
  c.u16(id);
  c.u16(schema_id);
  c.str(topic);
  c.str(message_encoding);
  Bytes m;
  for (const auto& [k, v] : metadata) {
    m.str(k);
    m.str(v);
  }
  c.str(m.b);
  std::string rec;
  append_record(rec, kChannel, c.b);
  w.emit(rec);
  w.channels.push_back({id, std::move(c.b)});
  w.sequence.push_back(0);
  w.channel_counts.push_back(0);
  return id;
}

void McapWriter::write_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                               std::uint64_t publish_time_ns, std::string_view data) {
  Impl& w = *impl_;
  if (w.failed || w.finished) return;
  if (channel_id == 0 || channel_id > w.channels.size()) {
    w.fail(Errc::invalid_argument,
           w.name + ": message on unknown channel " + std::to_string(channel_id));
    return;
  }
  w.start();
  if (w.chunk.empty()) {
    w.chunk_start_ns = log_time_ns;
    w.chunk_end_ns = log_time_ns;
  }
  w.chunk_start_ns = std::min(w.chunk_start_ns, log_time_ns);
  w.chunk_end_ns = std::max(w.chunk_end_ns, log_time_ns);
  w.chunk_index[channel_id].emplace_back(log_time_ns, w.chunk.size());
  // Message: channel_id uint16, sequence uint32, log_time uint64,
  // publish_time uint64, data (the rest of the record).
  Bytes m;
  m.u8(kMessage);
  m.u64(2 + 4 + 8 + 8 + data.size());
  m.u16(channel_id);
  m.u32(w.sequence[channel_id]++);
  m.u64(log_time_ns);
  m.u64(publish_time_ns);
  w.chunk += m.b;
  w.chunk.append(data);

  if (w.message_count == 0) {
    w.start_ns = log_time_ns;
    w.end_ns = log_time_ns;
  }
  w.start_ns = std::min(w.start_ns, log_time_ns);
  w.end_ns = std::max(w.end_ns, log_time_ns);
  ++w.message_count;
  ++w.channel_counts[channel_id];
  if (w.chunk.size() >= w.options.chunk_size_bytes) w.close_chunk();
}

Status McapWriter::finish() {
  Impl& w = *impl_;
  if (w.finished) return w.failed ? Status(w.error) : Status{};
  w.finished = true;
  w.start();
  w.close_chunk();

  // DataEnd: data_section_crc = CRC of every byte from the file's start to here.
  {
    Bytes d;
    d.u32(w.crc);
    std::string rec;
    append_record(rec, kDataEnd, d.b);
    w.emit(rec);
  }

  // Summary section; its CRC runs from here through the footer's offsets.
  w.crc = 0;
  const std::uint64_t summary_start = w.position;
  struct Group {
    std::uint8_t opcode;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  const auto group = [&](std::uint8_t opcode, auto&& write_records) {
    const std::uint64_t start = w.position;
    write_records();
    if (w.position > start) groups.push_back({opcode, start, w.position - start});
  };
  std::string rec;
  group(kSchema, [&] {
    for (const auto& s : w.schemas) {
      rec.clear();
      append_record(rec, kSchema, s.content);
      w.emit(rec);
    }
  });
  group(kChannel, [&] {
    for (const auto& c : w.channels) {
      rec.clear();
      append_record(rec, kChannel, c.content);
      w.emit(rec);
    }
  });
  group(kStatistics, [&] {
    // Statistics: message_count u64, schema_count u16, channel_count u32,
    // attachment_count u32, metadata_count u32, chunk_count u32,
    // message_start_time u64, message_end_time u64,
    // channel_message_counts Map<uint16, uint64>.
    Bytes s;
    s.u64(w.message_count);
    s.u16(static_cast<std::uint16_t>(w.schemas.size()));
    s.u32(static_cast<std::uint32_t>(w.channels.size()));
    s.u32(0);
    s.u32(0);
    s.u32(static_cast<std::uint32_t>(w.chunk_indexes.size()));
    s.u64(w.start_ns);
    s.u64(w.end_ns);
    s.u32(static_cast<std::uint32_t>(w.channels.size() * 10));
    for (std::size_t id = 1; id < w.channel_counts.size(); ++id) {
      s.u16(static_cast<std::uint16_t>(id));
      s.u64(w.channel_counts[id]);
    }
    rec.clear();
    append_record(rec, kStatistics, s.b);
    w.emit(rec);
  });
  group(kChunkIndex, [&] {
    for (const auto& ci : w.chunk_indexes) {
      // ChunkIndex: message_start_time, message_end_time, chunk_start_offset,
      // chunk_length, message_index_offsets Map<uint16, uint64>,
      // message_index_length, compression String, compressed_size,
      // uncompressed_size.
      Bytes c;
      c.u64(ci.start_ns);
      c.u64(ci.end_ns);
      c.u64(ci.chunk_offset);
      c.u64(ci.chunk_length);
      c.u32(static_cast<std::uint32_t>(ci.message_index_offsets.size() * 10));
      for (const auto& [channel, offset] : ci.message_index_offsets) {
        c.u16(channel);
        c.u64(offset);
      }
      c.u64(ci.message_index_length);
      c.str(ci.compression);
      c.u64(ci.compressed_size);
      c.u64(ci.uncompressed_size);
      rec.clear();
      append_record(rec, kChunkIndex, c.b);
      w.emit(rec);
    }
  });

  // Summary Offset section: where each group of summary records starts.
  const std::uint64_t summary_offset_start = w.position;
  for (const auto& g : groups) {
    Bytes o;
    o.u8(g.opcode);
    o.u64(g.start);
    o.u64(g.length);
    rec.clear();
    append_record(rec, kSummaryOffset, o.b);
    w.emit(rec);
  }

  // Footer: summary_start, summary_offset_start, summary_crc (over the
  // summary and summary offset sections and the footer up to the CRC).
  Bytes f;
  f.u8(kFooter);
  f.u64(8 + 8 + 4);
  f.u64(summary_start);
  f.u64(summary_offset_start);
  w.emit(f.b);
  Bytes tail;
  tail.u32(w.crc);
  tail.raw(std::string_view(reinterpret_cast<const char*>(kMagic.data()), kMagic.size()));
  w.emit(tail.b);
  w.flush();
  if (w.file && !w.failed) w.finish_file();
  return w.failed ? Status(w.error) : Status{};
}

bool McapWriter::failed() const noexcept { return impl_->failed; }
std::uint64_t McapWriter::message_count() const noexcept { return impl_->message_count; }

}  // namespace odomice
