// SPDX-License-Identifier: MIT
// open_recording.cpp — picks the reader from the file's name and contents.
//
//  X.events → evemu 1.2 pair, X.desc must be beside it (a clear error if not)
//  X.desc   → its X.events if present, else read as one evemu file
//  anything else: sniffed from the first meaningful line — "# EVEMU ..." or
//  an evemu "N:/I:/E:" line → evemu; otherwise libinput-record YAML (whose
//  own checks then reject what is not a version-1 recording).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "line_reader.hpp"
#include "odomice/recording.hpp"
#include "readers.hpp"
#include "text_scan.hpp"

namespace odomice {
namespace {

using recording::at_line;

bool ends_with(const std::string& s, std::string_view suffix) { return std::string_view(s).ends_with(suffix); }

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

enum class Format { libinput, evemu };

Result<Format> sniff(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return recording::file_error(path, errno, "cannot open");
  char buf[4096];
  ssize_t n;
  do {
    n = ::read(fd, buf, sizeof buf);
  } while (n < 0 && errno == EINTR);
  const int read_errno = errno;
  ::close(fd);
  if (n < 0) return recording::file_error(path, read_errno, "read failed");
  if (n == 0) return Error{Errc::parse_error, at_line(path, 1, "file is empty (not a recording)")};
  const std::string_view head(buf, static_cast<std::size_t>(n));
  // Text recordings hold no control bytes other than tab / CR / LF.
  std::uint64_t line = 1;
  for (const char c : head) {
    const auto u = static_cast<unsigned char>(c);
    if (u == '\n') ++line;
    if (u < 0x20 && u != '\n' && u != '\r' && u != '\t') {
      return Error{Errc::parse_error, at_line(path, line, "binary data (not a recording)")};
    }
  }
  std::string_view rest = head;
  if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);  // UTF-8 BOM
  while (!rest.empty()) {
    const auto nl = rest.find('\n');
    const std::string_view l = recording::trim(rest.substr(0, nl));
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    if (l.empty()) continue;
    if (l.starts_with("# EVEMU")) return Format::evemu;
    if (l[0] == '#') continue;
    if (l.size() >= 2 && l[1] == ':' && (l[0] == 'N' || l[0] == 'I' || l[0] == 'E')) return Format::evemu;
    return Format::libinput;
  }
  if (ends_with(path, ".evemu")) return Format::evemu;
  return Format::libinput;
}

}  // namespace

Result<std::unique_ptr<Source>> open_recording(const std::string& path) {
  if (ends_with(path, ".events")) {
    const std::string desc = path.substr(0, path.size() - 7) + ".desc";
    if (!exists(desc))
      return Error{Errc::not_found, desc + ": missing: the evemu description must be beside " + path};
    if (!exists(path)) return Error{Errc::not_found, path + ": cannot open: no such file"};
    return recording::open_evemu_recording(desc, path);
  }
  if (ends_with(path, ".desc")) {
    const std::string events = path.substr(0, path.size() - 5) + ".events";
    if (exists(events)) return recording::open_evemu_recording(path, events);
  }
  auto format = sniff(path);
  if (!format) return std::move(format).error();
  if (*format == Format::evemu) return recording::open_evemu_recording(path, path);
  return recording::open_libinput_recording(path);
}

}  // namespace odomice
