// SPDX-License-Identifier: MIT
// An MCAP file taken apart record by record for tst_mcap_writer, from the
// spec (mcap.dev/spec) and independently of the writer: the test then checks
// each field against what it wrote. Chunks are decompressed with libzstd's
// one-shot API, not the writer's context. Malformed input sets `error` (the
// first problem, with its byte offset) instead of crashing the test.
#pragma once

#include <zstd.h>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mcap_layout {

// Little-endian fields read from one record's content; reading past its end
// sets `overrun` and yields zeros.
struct Fields {
  std::string_view b;
  std::size_t at = 0;
  bool overrun = false;

  std::uint64_t le(int n) {
    if (at + std::size_t(n) > b.size()) {
      overrun = true;
      at = b.size();
      return 0;
    }
    std::uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + std::size_t(i)]);
    at += std::size_t(n);
    return v;
  }
  std::uint8_t u8() { return std::uint8_t(le(1)); }
  std::uint16_t u16() { return std::uint16_t(le(2)); }
  std::uint32_t u32() { return std::uint32_t(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string_view bytes(std::uint64_t n) {
    if (n > b.size() - at) {
      overrun = true;
      at = b.size();
      return {};
    }
    const auto s = b.substr(at, std::size_t(n));
    at += std::size_t(n);
    return s;
  }
  std::string_view str() { return bytes(u32()); }
  std::string_view rest() { return bytes(b.size() - at); }
};

struct Record {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;  // of the opcode byte, in the file (or in a chunk's records)
  std::uint64_t length = 0;  // the whole record: 1 + 8 + content
  std::string_view content;
};

// The records in [begin, end) of `b`.
inline std::vector<Record> records(std::string_view b, std::uint64_t begin, std::uint64_t end,
                                   std::string& error) {
  std::vector<Record> out;
  for (std::uint64_t at = begin; at < end;) {
    Fields f{b.substr(0, std::size_t(end)), std::size_t(at)};
    Record r;
    r.offset = at;
    r.opcode = f.u8();
    const std::uint64_t n = f.u64();
    r.content = f.bytes(n);
    if (f.overrun) {
      error = "record at byte " + std::to_string(at) + " runs past byte " + std::to_string(end);
      return out;
    }
    r.length = 9 + n;
    out.push_back(r);
    at += r.length;
  }
  return out;
}

struct Message {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;
  std::string data;
};

struct Chunk {
  std::uint64_t offset = 0, length = 0;  // the Chunk record in the file
  std::uint64_t start_time = 0, end_time = 0, uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  std::uint64_t records_size = 0;  // as stored (compressed)
  std::string records;             // decompressed
  // Per channel: (log time, offset of the Message record in `records`), in
  // the order the Message records come.
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> messages;
  // The MessageIndex records right after the chunk: channel -> file offset,
  // and each one's entries.
  std::map<std::uint16_t, std::uint64_t> index_offsets;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index_entries;
  std::uint64_t index_length = 0;
};

struct ChunkIndex {
  std::uint64_t start_time = 0, end_time = 0, chunk_offset = 0, chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0, uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
  std::uint64_t start_time = 0, end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_counts;
};

struct SummaryOffset {
  std::uint8_t opcode = 0;
  std::uint64_t start = 0, length = 0;
};

struct File {
  std::string error;  // "" when every record parsed
  std::vector<Chunk> chunks;
  std::vector<Message> messages;  // in file order, from the decompressed chunks
  std::uint64_t data_end_offset = 0;
  std::uint32_t data_crc = 0;
  std::uint64_t summary_start = 0, summary_offset_start = 0, footer_offset = 0;
  std::uint32_t summary_crc = 0;
  std::vector<Record> summary;  // Summary section records
  std::vector<ChunkIndex> chunk_indexes;
  std::vector<Statistics> statistics;
  std::vector<SummaryOffset> summary_offsets;
};

inline void parse_chunk(const Record& r, File& file) {
  Chunk c;
  c.offset = r.offset;
  c.length = r.length;
  Fields f{r.content};
  c.start_time = f.u64();
  c.end_time = f.u64();
  c.uncompressed_size = f.u64();
  c.uncompressed_crc = f.u32();
  c.compression = std::string(f.str());
  c.records_size = f.u64();
  const std::string_view stored = f.bytes(c.records_size);
  if (f.overrun || f.at != f.b.size()) {
    file.error = "chunk at byte " + std::to_string(r.offset) + ": fields do not fill its content";
    return;
  }
  if (c.compression == "zstd") {
    // The frame must say its size (readers allocate from the chunk's
    // uncompressed_size, but the frame is checked to agree).
    if (ZSTD_getFrameContentSize(stored.data(), stored.size()) != c.uncompressed_size) {
      file.error = "chunk at byte " + std::to_string(r.offset) + ": zstd frame size is not uncompressed_size";
      return;
    }
    c.records.resize(std::size_t(c.uncompressed_size));
    const std::size_t n = ZSTD_decompress(c.records.data(), c.records.size(), stored.data(), stored.size());
    if (ZSTD_isError(n) || n != c.uncompressed_size) {
      file.error = "chunk at byte " + std::to_string(r.offset) + ": zstd: " +
                   (ZSTD_isError(n) ? ZSTD_getErrorName(n) : "short frame");
      return;
    }
  } else if (c.compression.empty()) {
    c.records = std::string(stored);
  } else {
    file.error = "chunk at byte " + std::to_string(r.offset) + ": compression '" + c.compression + "'";
    return;
  }
  for (const Record& m : records(c.records, 0, c.records.size(), file.error)) {
    if (m.opcode != 0x05) {
      file.error = "chunk at byte " + std::to_string(r.offset) + ": a record that is no Message";
      return;
    }
    Fields mf{m.content};
    Message msg;
    msg.channel = mf.u16();
    msg.sequence = mf.u32();
    msg.log_time = mf.u64();
    msg.publish_time = mf.u64();
    msg.data = std::string(mf.rest());
    c.messages[msg.channel].emplace_back(msg.log_time, m.offset);
    file.messages.push_back(std::move(msg));
  }
  file.chunks.push_back(std::move(c));
}

inline void parse_message_index(const Record& r, File& file) {
  if (file.chunks.empty()) {
    file.error = "message index at byte " + std::to_string(r.offset) + " before any chunk";
    return;
  }
  Chunk& c = file.chunks.back();
  Fields f{r.content};
  const std::uint16_t channel = f.u16();
  Fields entries{f.str()};
  auto& list = c.index_entries[channel];
  while (!entries.overrun && entries.at < entries.b.size()) {
    const std::uint64_t t = entries.u64();
    list.emplace_back(t, entries.u64());
  }
  if (f.overrun || entries.overrun) file.error = "message index at byte " + std::to_string(r.offset);
  c.index_offsets[channel] = r.offset;
  c.index_length += r.length;
}

inline void parse_summary(File& file) {
  for (const Record& r : file.summary) {
    Fields f{r.content};
    if (r.opcode == 0x08) {
      ChunkIndex ci;
      ci.start_time = f.u64();
      ci.end_time = f.u64();
      ci.chunk_offset = f.u64();
      ci.chunk_length = f.u64();
      Fields map{f.str()};
      while (!map.overrun && map.at < map.b.size()) {
        const std::uint16_t channel = map.u16();
        ci.message_index_offsets[channel] = map.u64();
      }
      ci.message_index_length = f.u64();
      ci.compression = std::string(f.str());
      ci.compressed_size = f.u64();
      ci.uncompressed_size = f.u64();
      if (f.overrun || map.overrun) file.error = "chunk index at byte " + std::to_string(r.offset);
      file.chunk_indexes.push_back(std::move(ci));
    } else if (r.opcode == 0x0B) {
      Statistics s;
      s.message_count = f.u64();
      s.schema_count = f.u16();
      s.channel_count = f.u32();
      s.attachment_count = f.u32();
      s.metadata_count = f.u32();
      s.chunk_count = f.u32();
      s.start_time = f.u64();
      s.end_time = f.u64();
      Fields map{f.str()};
      while (!map.overrun && map.at < map.b.size()) {
        const std::uint16_t channel = map.u16();
        s.channel_counts[channel] = map.u64();
      }
      if (f.overrun || map.overrun) file.error = "statistics at byte " + std::to_string(r.offset);
      file.statistics.push_back(std::move(s));
    }
  }
}

// Takes `b` apart: magic, data section (chunks with their message indexes),
// DataEnd, footer, summary and summary offset sections.
inline File parse(std::string_view b) {
  File file;
  const std::string_view magic("\x89MCAP0\r\n", 8);
  if (b.size() < 8 + 29 + 8 || b.substr(0, 8) != magic || b.substr(b.size() - 8) != magic) {
    file.error = "no MCAP magic at both ends";
    return file;
  }
  file.footer_offset = b.size() - 8 - 29;
  Fields footer{b.substr(std::size_t(file.footer_offset))};
  if (footer.u8() != 0x02 || footer.u64() != 20) {
    file.error = "no Footer before the trailing magic";
    return file;
  }
  file.summary_start = footer.u64();
  file.summary_offset_start = footer.u64();
  file.summary_crc = footer.u32();
  if (file.summary_start > file.summary_offset_start || file.summary_offset_start > file.footer_offset) {
    file.error = "footer offsets out of order";
    return file;
  }
  for (const Record& r : records(b, 8, file.summary_start, file.error)) {
    if (!file.error.empty()) return file;
    if (file.data_end_offset != 0) {
      file.error = "a record after DataEnd, at byte " + std::to_string(r.offset);
      return file;
    }
    if (r.opcode == 0x06) parse_chunk(r, file);
    if (r.opcode == 0x07) parse_message_index(r, file);
    if (r.opcode == 0x05) file.error = "a Message outside any chunk, at byte " + std::to_string(r.offset);
    if (r.opcode == 0x0F) {
      file.data_end_offset = r.offset;
      file.data_crc = Fields{r.content}.u32();
    }
  }
  if (file.error.empty() && file.data_end_offset == 0) file.error = "no DataEnd before the summary";
  if (!file.error.empty()) return file;
  file.summary = records(b, file.summary_start, file.summary_offset_start, file.error);
  for (const Record& r : records(b, file.summary_offset_start, file.footer_offset, file.error)) {
    Fields f{r.content};
    SummaryOffset o;
    o.opcode = f.u8();
    o.start = f.u64();
    o.length = f.u64();
    if (r.opcode != 0x0E || f.overrun) file.error = "not a SummaryOffset at byte " + std::to_string(r.offset);
    file.summary_offsets.push_back(o);
  }
  if (file.error.empty()) parse_summary(file);
  return file;
}

}  // namespace mcap_layout
