// SPDX-License-Identifier: MIT
// line_reader.hpp — buffered, bounded line reader over a byte range of a file.
//
// The recording parsers are line-oriented on purpose (no YAML library: a
// DOM of a 200 MB recording would cost gigabytes and be far too slow). This
// reader hands out one line at a time from big read(2)s, so memory is one
// fixed buffer whatever the file's length, and no line may exceed
// kRecordingMaxLineBytes (a binary or corrupt file cannot make us grow).
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "odomice/error.hpp"
#include "odomice/recording.hpp"

namespace odomice::recording {

struct Line {
  std::string_view text;     // without '\n' (and without a trailing '\r')
  std::uint64_t number = 0;  // 1-based line number in the file
  std::uint64_t offset = 0;  // byte offset of the line's first character
  std::uint64_t end = 0;     // byte offset just after the line (after its '\n')
  bool has_newline = false;  // false only for a final line cut off at EOF
};

class LineReader {
 public:
  static constexpr std::uint64_t kToEof = UINT64_MAX;

  // Opens `path` and positions at `begin` (byte offset of a line start whose
  // number is `first_line`); reads stop at `end` (exclusive).
  static Result<std::unique_ptr<LineReader>> open(const std::string& path, std::uint64_t begin = 0,
                                                  std::uint64_t end = kToEof,
                                                  std::uint64_t first_line = 1,
                                                  std::size_t buffer_bytes = 1 << 20);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // Next line into `out`: returns true, or false at the end of the range or
  // on error (then error() is set). The view stays valid until the next call.
  // Inline for the usual case, a whole line in the buffer (it runs once per
  // line of a recording; with parse_event()'s line-end sentinel the reader
  // went from 2,150 to 2,030 instructions per frame); next_slow()
  // does the rest (reading more, the BOM, too long lines, the last line).
  bool next(Line& out) {
    if (!failed_ && buf_offset_ + pos_ > 0) {
      const char* start = buf_.get() + pos_;
      const std::size_t avail = len_ - pos_;
      const void* nl = avail ? std::memchr(start, '\n', avail) : nullptr;
      const std::size_t n = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - start) : 0;
      if (nl && n <= kRecordingMaxLineBytes) {
        std::size_t text_len = n;
        if (text_len > 0 && start[text_len - 1] == '\r') --text_len;
        out.text = std::string_view(start, text_len);
        out.number = line_no_++;
        out.offset = buf_offset_ + pos_;
        out.has_newline = true;
        pos_ += n + 1;
        out.end = buf_offset_ + pos_;
        return true;
      }
    }
    return next_slow(out);
  }
  // As next(), but first passes over the lines for which skip(text) is true
  // (they are counted, not returned); `text` is what next() would return.
  // For the pre-scan's events sections (millions of lines only checked for
  // where the section ends): complete lines in the buffer are tested right
  // there, without filling a Line — measured (callgrind, 4 mice at 1 kHz):
  // the pre-scan went from 144 to 89 instructions per line. Lines next()
  // must judge (cut by the buffer's end, too long, at offset 0 with a BOM)
  // go through next().
  template <class Skip>
  bool next_skipping(Line& out, Skip&& skip) {
    for (;;) {
      if (failed_) return false;
      if (buf_offset_ + pos_ > 0) {
        const char* start = buf_.get() + pos_;
        const char* const stop = buf_.get() + len_;
        while (start < stop) {
          const char* nl = static_cast<const char*>(std::memchr(start, '\n', static_cast<std::size_t>(stop - start)));
          if (!nl) break;
          std::size_t n = static_cast<std::size_t>(nl - start);
          if (n > kRecordingMaxLineBytes) break;
          if (n > 0 && start[n - 1] == '\r') --n;
          if (!skip(std::string_view(start, n))) break;
          ++line_no_;
          start = nl + 1;
        }
        pos_ = static_cast<std::size_t>(start - buf_.get());
      }
      if (!next(out)) return false;
      if (!skip(out.text)) return true;
    }
  }

  bool failed() const { return failed_; }
  const Error& error() const { return error_; }
  const std::string& path() const { return path_; }

 private:
  LineReader() = default;
  bool next_slow(Line& out);
  bool fill();  // reads more bytes; false at end of range or error

  std::string path_;
  int fd_ = -1;
  std::unique_ptr<char[]> buf_;
  std::size_t cap_ = 0;
  std::size_t pos_ = 0;   // next unread byte in buf_
  std::size_t len_ = 0;   // valid bytes in buf_
  std::uint64_t buf_offset_ = 0;  // file offset of buf_[0]
  std::uint64_t end_ = kToEof;
  std::uint64_t line_no_ = 1;
  bool eof_ = false;
  bool failed_ = false;
  Error error_;
};

// An io/not_found/permission error for `path` from errno.
Error file_error(const std::string& path, int errno_value, std::string_view what);

}  // namespace odomice::recording
