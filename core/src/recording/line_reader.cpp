// SPDX-License-Identifier: MIT
#include "line_reader.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "odomice/recording.hpp"

namespace odomice::recording {

Error file_error(const std::string& path, int errno_value, std::string_view what) {
  Errc code = Errc::io_error;
  if (errno_value == ENOENT) code = Errc::not_found;
  if (errno_value == EACCES || errno_value == EPERM) code = Errc::permission_denied;
  return Error{code, path + ": " + std::string(what) + ": " + std::strerror(errno_value)};
}

Result<std::unique_ptr<LineReader>> LineReader::open(const std::string& path, std::uint64_t begin,
                                                     std::uint64_t end, std::uint64_t first_line,
                                                     std::size_t buffer_bytes) {
  std::unique_ptr<LineReader> r(new LineReader());
  r->path_ = path;
  r->fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (r->fd_ < 0) return file_error(path, errno, "cannot open");
  if (begin > 0 && ::lseek(r->fd_, static_cast<off_t>(begin), SEEK_SET) < 0)
    return file_error(path, errno, "cannot seek");
  // The buffer must hold the longest allowed line plus room to read more.
  r->cap_ = std::max(buffer_bytes, 2 * kRecordingMaxLineBytes);
  r->buf_.reset(new char[r->cap_]);
  r->buf_offset_ = begin;
  r->end_ = end;
  r->line_no_ = first_line;
  return r;
}

LineReader::~LineReader() {
  if (fd_ >= 0) ::close(fd_);
}

bool LineReader::fill() {
  if (eof_ || failed_) return false;
  // Keep the unread tail, then read as much as fits (bounded by end_).
  if (pos_ > 0) {
    std::memmove(buf_.get(), buf_.get() + pos_, len_ - pos_);
    buf_offset_ += pos_;
    len_ -= pos_;
    pos_ = 0;
  }
  std::size_t want = cap_ - len_;
  const std::uint64_t file_pos = buf_offset_ + len_;
  if (end_ != kToEof) {
    if (file_pos >= end_) {
      eof_ = true;
      return false;
    }
    want = static_cast<std::size_t>(std::min<std::uint64_t>(want, end_ - file_pos));
  }
  for (;;) {
    const ssize_t n = ::read(fd_, buf_.get() + len_, want);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      failed_ = true;
      error_ = file_error(path_, errno, "read failed");
      return false;
    }
    if (n == 0) {
      eof_ = true;
      return false;
    }
    len_ += static_cast<std::size_t>(n);
    return true;
  }
}

bool LineReader::next_slow(Line& out) {
  if (failed_) return false;
  for (;;) {
    const char* start = buf_.get() + pos_;
    const std::size_t avail = len_ - pos_;
    const void* nl = avail ? std::memchr(start, '\n', avail) : nullptr;
    std::size_t n = 0;
    bool has_nl = false;
    if (nl) {
      n = static_cast<std::size_t>(static_cast<const char*>(nl) - start);
      has_nl = true;
    } else if (avail >= kRecordingMaxLineBytes) {
      failed_ = true;
      error_ = Error{Errc::parse_error, path_ + ":" + std::to_string(line_no_) + ": line longer than " +
                                            std::to_string(kRecordingMaxLineBytes) +
                                            " bytes (not a recording?)"};
      return false;
    } else if (fill()) {
      continue;
    } else if (failed_ || avail == 0) {
      return false;
    } else {
      n = avail;  // final line without '\n'
    }
    if (n > kRecordingMaxLineBytes) {
      failed_ = true;
      error_ = Error{Errc::parse_error, path_ + ":" + std::to_string(line_no_) + ": line longer than " +
                                            std::to_string(kRecordingMaxLineBytes) +
                                            " bytes (not a recording?)"};
      return false;
    }
    std::size_t text_len = n;
    if (text_len > 0 && start[text_len - 1] == '\r') --text_len;
    out.text = std::string_view(start, text_len);
    out.number = line_no_++;
    out.offset = buf_offset_ + pos_;
    if (out.offset == 0 && out.text.starts_with("\xEF\xBB\xBF")) out.text.remove_prefix(3);  // UTF-8 BOM
    out.has_newline = has_nl;
    pos_ += n + (has_nl ? 1 : 0);
    out.end = buf_offset_ + pos_;
    return true;
  }
}

}  // namespace odomice::recording
