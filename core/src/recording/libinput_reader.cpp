// SPDX-License-Identifier: MIT
// libinput_reader.cpp — streaming reader of `libinput record` YAML, version 1.
//
// Deliberately NOT a general YAML parser (nor a YAML library): a recording
// is a few header keys followed by millions of `- [sec, usec, type, code,
// value]` lines, and a DOM of it costs gigabytes and runs two orders of
// magnitude slower (see tests/bench/bench_recording_load.cpp). Instead:
//  1. a pre-scan reads the file once, line by line, tracking only the
//     indentation structure libinput writes (top-level keys, the `devices:`
//     list, each device's keys), collecting each device's header fields and
//     the byte range of its `events:` section (libinput writes one section
//     per device: the first streamed live, the others appended on exit);
//  2. one cursor per device (own file handle and buffer) parses its section
//     lazily; MergedSource merges them by timestamp.
// A recording whose writer was killed before close() continues in spool
// files beside it (PATH.devN.part, see recover_spools()): the pre-scan
// reads their headers too and their cursors read them.
// Memory is a fixed buffer per device, whatever the file's length. Unknown
// keys, comments, `hid:` / `libinput:` entries are skipped by indentation.
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <cstring>

#include "frame_assembler.hpp"
#include "line_reader.hpp"
#include "merged_source.hpp"
#include "odomice/log.hpp"
#include "odomice/recording.hpp"
#include "readers.hpp"
#include "text_scan.hpp"

namespace odomice::recording {
namespace {

constexpr std::size_t npos = std::string_view::npos;

bool is_item(std::string_view rest) { return rest == "-" || rest.starts_with("- "); }

struct DeviceSection {
  DeviceInfo info;
  std::string device_group;  // udev LIBINPUT_DEVICE_GROUP
  std::string file;          // the recording, or its spool PATH.devN.part
  bool has_events = false;
  std::uint64_t events_begin = 0;
  std::uint64_t events_end = LineReader::kToEof;
  std::uint64_t events_line = 0;
};

std::optional<std::array<std::uint16_t, 4>> parse_id(std::string_view v) {
  v = trim(v);
  if (v.size() < 2 || v.front() != '[') return std::nullopt;
  const char* p = v.data() + 1;
  const char* end = v.data() + v.size();
  std::array<std::uint16_t, 4> id{};
  for (std::size_t i = 0; i < 4; ++i) {
    skip_spaces(p, end);
    auto n = parse_int<std::int64_t>(p, end);
    if (!n || *n < 0 || *n > 0xffff) return std::nullopt;
    id[i] = static_cast<std::uint16_t>(*n);
    skip_spaces(p, end);
    if (p == end || *p != (i < 3 ? ',' : ']')) return std::nullopt;
    ++p;
  }
  return id;
}

// ---- pass 1: headers and section offsets ---------------------------------

// Whether a YAML flow list of integers ("[0, 1, 8, 11] # EV_REL") holds 0 and 1.
bool has_codes_0_and_1(std::string_view list) {
  const auto open = list.find('['), close = list.find(']');
  if (open == std::string_view::npos || close == std::string_view::npos || close < open) return false;
  bool zero = false, one = false;
  const char* p = list.data() + open + 1;
  const char* end = list.data() + close;
  while (p < end) {
    while (p < end && (*p == ' ' || *p == ',')) ++p;
    if (p >= end) break;
    const auto code = parse_int<std::int64_t>(p, end);
    if (!code) return false;
    zero = zero || *code == 0;
    one = one || *code == 1;
  }
  return zero && one;
}


// The pre-scan's state, kept across files: an interrupted RecordingWriter
// leaves devices 1.. in spool files that continue the main file's
// `devices:` list (see recover_spools()).
struct HeaderScan {
  std::optional<std::int64_t> ndevices;
  std::uint64_t ndevices_line = 0;
  bool have_version = false;
  std::vector<DeviceSection> devs;
  enum class Top { none, devices, other } top = Top::none;
  enum class Sub { none, evdev, udev, events, other } sub = Sub::none;
  bool in_dev = false;
  std::size_t di = 0, dk = 0, sub_col = npos;
  bool in_props = false;
  bool in_codes = false;  // inside a device's evdev "codes:" map

  // Scans `path` (the recording, or one of its spools) line by line.
  Status scan(const std::string& path);
};

Status HeaderScan::scan(const std::string& path) {
  auto opened = LineReader::open(path);
  if (!opened) return std::move(opened).error();
  LineReader& reader = **opened;

  // Lines inside an events section are only checked for where the section
  // ends (a line back at the device's key column).
  const auto inside_events = [this](std::string_view s) {
    const std::size_t col = leading_spaces(s);
    const std::string_view rest = s.substr(col);
    return rest.empty() || rest[0] == '#' || col > dk || (col == dk && is_item(rest));
  };
  Line ln;
  while (sub == Sub::events ? reader.next_skipping(ln, inside_events) : reader.next(ln)) {
    std::string_view s = ln.text;
    std::size_t col = leading_spaces(s);
    std::string_view rest = s.substr(col);
    if (sub == Sub::events) {  // next_skipping() stopped at the line after the section
      devs.back().events_end = ln.offset;
      sub = Sub::none;
    }
    if (rest.empty() || rest[0] == '#') continue;
    if (rest[0] == '\t') return parse_error(path, ln.number, "tab used for indentation (not valid YAML)");
    if (std::memchr(s.data(), '\0', s.size()))
      return parse_error(path, ln.number, "binary data (not a libinput recording)");

    if (col == 0 && !is_item(rest)) {  // a top-level key
      if (rest == "---" || rest.starts_with("--- ")) continue;
      if (rest == "...") break;
      in_dev = false;
      const auto kv = split_key(rest);
      if (!kv) return parse_error(path, ln.number, "expected a top-level 'key: value' line");
      const auto value = yaml_scalar(kv->value).value_or(std::string());
      top = Top::other;
      if (kv->key == "version") {
        const auto v = parse_whole_int<std::int64_t>(value);
        if (!v) return parse_error(path, ln.number, "'version' is not an integer");
        if (*v != 1)
          return Error{Errc::unsupported, at_line(path, ln.number, "recording format version " +
                                                                      std::to_string(*v) +
                                                                      " is not supported (only version 1)")};
        have_version = true;
      } else if (kv->key == "ndevices") {
        ndevices = parse_whole_int<std::int64_t>(value);
        ndevices_line = ln.number;
        if (!ndevices || *ndevices < 0) return parse_error(path, ln.number, "'ndevices' is not a count");
        if (static_cast<std::uint64_t>(*ndevices) > kRecordingMaxDevices)
          return parse_error(path, ln.number, "ndevices " + std::to_string(*ndevices) + " exceeds the limit of " +
                                                  std::to_string(kRecordingMaxDevices));
      } else if (kv->key == "devices") {
        if (!value.empty() && value != "[]")
          return parse_error(path, ln.number, "'devices' must be a block list");
        top = Top::devices;
      }
      continue;
    }
    if (top != Top::devices) continue;  // inside an ignored top-level key

    if (is_item(rest) && (!in_dev || col == di)) {  // "- node: ..." starts a device
      if (devs.size() == kRecordingMaxDevices)
        return parse_error(path, ln.number,
                           "more than " + std::to_string(kRecordingMaxDevices) + " devices in one recording");
      devs.emplace_back();
      devs.back().file = path;
      in_dev = true;
      di = col;
      std::size_t k = 1;
      while (k < rest.size() && rest[k] == ' ') ++k;
      dk = col + k;
      col = dk;
      rest = rest.substr(k);
      sub = Sub::none;
      if (rest.empty()) continue;
    }
    if (!in_dev || col < dk) continue;
    DeviceSection& dev = devs.back();

    if (col == dk) {  // a key of the device
      const auto kv = split_key(rest);
      sub = Sub::other;
      sub_col = npos;
      in_props = false;
      in_codes = false;
      if (!kv) continue;  // e.g. the closing "]" of a multi-line hid: list
      if (kv->key == "node") {
        dev.info.node = yaml_scalar(kv->value).value_or(std::string());
      } else if (kv->key == "evdev") {
        sub = Sub::evdev;
      } else if (kv->key == "udev") {
        sub = Sub::udev;
      } else if (kv->key == "events") {
        const auto value = yaml_scalar(kv->value).value_or("?");
        if (value == "[]") continue;
        if (!value.empty())
          return parse_error(path, ln.number, "'events' must be a block list as libinput writes it");
        sub = Sub::events;
        dev.has_events = true;
        dev.events_begin = ln.end;
        dev.events_line = ln.number + 1;
      }
      continue;
    }

    // col > dk: inside a device key
    if (sub == Sub::evdev) {
      if (sub_col == npos) sub_col = col;
      if (in_codes && col > sub_col) {
        // "TYPE: [CODE, ...] # EV_NAME": the codes of one event type. A
        // mouse declares EV_REL (2) with REL_X (0) and REL_Y (1).
        const auto kv = split_key(rest);
        if (kv && kv->key == "2") dev.info.reports_rel_xy = has_codes_0_and_1(kv->value);
        continue;
      }
      if (col != sub_col) continue;
      const auto kv = split_key(rest);
      if (!kv) continue;
      in_codes = kv->key == "codes";
      if (in_codes) {
        dev.info.reports_rel_xy = false;  // until its EV_REL line says otherwise
      } else if (kv->key == "name" || kv->key == "phys") {
        auto v = yaml_scalar(kv->value);
        if (!v) return parse_error(path, ln.number, "unterminated quoted string in evdev '" +
                                                        std::string(kv->key) + "'");
        (kv->key == "name" ? dev.info.name : dev.info.phys) = std::move(*v);
      } else if (kv->key == "id") {
        const auto id = parse_id(kv->value);
        if (!id) return parse_error(path, ln.number, "evdev 'id' must be [bustype, vendor, product, version]");
        dev.info.bustype = (*id)[0];
        dev.info.vendor = (*id)[1];
        dev.info.product = (*id)[2];
        dev.info.version = (*id)[3];
      }
    } else if (sub == Sub::udev) {
      if (sub_col == npos) sub_col = col;
      if (col == sub_col && !is_item(rest)) {
        const auto kv = split_key(rest);
        in_props = kv && kv->key == "properties" && kv->value.empty();
      } else if (in_props && is_item(rest)) {
        const auto prop = yaml_scalar(rest.substr(1)).value_or(std::string());
        const auto eq = prop.find('=');
        if (eq == std::string::npos) continue;
        const std::string_view key(prop.data(), eq);
        const std::string_view value = std::string_view(prop).substr(eq + 1);
        if (key == "LIBINPUT_DEVICE_GROUP") {
          dev.device_group = std::string(value);
        } else if (key == "MOUSE_DPI") {
          dev.info.mouse_dpi = parse_mouse_dpi(value);
          if (!dev.info.mouse_dpi)
            log_warning(at_line(path, ln.number, "cannot parse MOUSE_DPI '" + std::string(value) + "'; ignored"));
        }
      }
    }
  }
  if (reader.failed()) return reader.error();
  return {};
}

std::string spool_path(const std::string& path, std::size_t device) {
  return path + ".dev" + std::to_string(device) + ".part";
}

bool file_exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

// A RecordingWriter killed before close() (SIGKILL, power loss) leaves
// devices 1.. in PATH.devN.part, each the next item of the `devices:` list
// (header, then its events): the main file lists fewer devices than its
// `ndevices`. When every missing device's spool is beside the file, read
// them as the rest of the recording, with a warning; else the error says
// which spool is missing. Only files named after the user's own file are
// opened. A spool still empty (killed between flushing the main file and
// it, before its first frame ever reached the disk) holds no device: that
// device is left out, with a warning — the others' frames still read.
Status recover_spools(const std::string& path, HeaderScan& scan) {
  const std::size_t in_file = scan.devs.size();
  const auto want = static_cast<std::size_t>(*scan.ndevices);
  for (std::size_t k = in_file; k < want; ++k) {
    if (!file_exists(spool_path(path, k))) {
      std::string what = "ndevices is " + std::to_string(want) + " but the file lists " +
                         std::to_string(in_file) + " device(s)";
      if (k > in_file || file_exists(spool_path(path, k + 1)))
        what += " and the spool " + spool_path(path, k) + " of an interrupted recording is missing";
      return parse_error(path, scan.ndevices_line, what);
    }
  }
  std::size_t left_out = 0;
  for (std::size_t k = in_file; k < want; ++k) {
    const std::string spool = spool_path(path, k);
    const std::size_t before = scan.devs.size();
    // A spool starts at a device item, as if the main file went on.
    scan.top = HeaderScan::Top::devices;
    scan.sub = HeaderScan::Sub::none;
    scan.in_dev = false;
    if (Status s = scan.scan(spool); !s) return s;
    if (scan.devs.size() == before) {
      struct stat st {};
      if (::stat(spool.c_str(), &st) == 0 && st.st_size == 0) {
        log_warning(spool + ": empty (the recorder was killed before its first flush); device " +
                    std::to_string(k) + " is left out");
        ++left_out;
        continue;
      }
      return parse_error(spool, 1, "holds no device section (not a spool of " + base_name(path) + ")");
    }
    if (scan.devs.size() != before + 1)
      return parse_error(spool, 1, "holds " + std::to_string(scan.devs.size() - before) +
                                       " device sections (a spool holds one)");
  }
  log_warning(path + ": interrupted recording (ndevices " + std::to_string(want) + ", " +
              std::to_string(in_file) + " in the file): devices " + std::to_string(in_file) + ".." +
              std::to_string(want - 1) + " read from " + base_name(path) + ".dev" + std::to_string(in_file) +
              ".part" + (want - 1 > in_file ? ".." + base_name(spool_path(path, want - 1)) : std::string()) +
              (left_out ? " (" + std::to_string(left_out) + " empty, left out)" : std::string()) +
              "; `cat` the file and its spools in device order into one file to keep it whole");
  return {};
}

Result<std::vector<DeviceSection>> scan_headers(const std::string& path) {
  HeaderScan scan;
  if (Status s = scan.scan(path); !s) return s.error();
  if (!scan.have_version) return parse_error(path, 1, "missing 'version:' (not a libinput recording)");
  if (!scan.ndevices) return parse_error(path, 1, "missing 'ndevices:'");
  if (static_cast<std::size_t>(*scan.ndevices) > scan.devs.size()) {
    if (Status s = recover_spools(path, scan); !s) return s.error();
  } else if (static_cast<std::size_t>(*scan.ndevices) != scan.devs.size()) {
    return parse_error(path, scan.ndevices_line,
                       "ndevices is " + std::to_string(*scan.ndevices) + " but the file lists " +
                           std::to_string(scan.devs.size()) + " device(s)");
  }
  std::vector<DeviceSection> devs = std::move(scan.devs);
  // RecordingWriter refuses to write one: nothing could be tracked from it.
  if (devs.empty()) return parse_error(path, scan.ndevices_line, "the recording lists no devices (ndevices: 0)");
  for (auto& d : devs) {
    d.info.port = port_from_phys(d.info.phys);
    if (d.info.port.empty()) d.info.port = port_from_device_group(d.device_group);
  }
  return devs;
}

// ---- pass 2: one cursor per device's events section ----------------------

// The "sec, usec," prefix of the last event line the fast parser read, as
// bytes: every event of a frame carries the same stamp, so the next lines
// usually start with the same bytes and their two numbers need no parsing.
struct StampPrefix {
  std::size_t len = 0;  // 0: none; else <= 16
  char bytes[16] = {};
  std::uint64_t mask0 = 0, mask1 = 0;  // the first len bytes of two 8-byte words
  std::int64_t sec = 0, usec = 0;
};

std::uint64_t load8(const char* p) {
  std::uint64_t w;
  std::memcpy(&w, p, 8);
  return w;
}

// The five numbers of "sec, usec, type, code, value]" into v, p left after
// the ']'; false when the line is not in that exact shape with numbers of at
// most 18 digits (then parse_event's general loop decides, and words the
// error). Hand-optimised, because this is the reader's inner loop (millions
// of lines): the line's '\n' (or its first ']') is a sentinel that stops
// every inner loop, so no character is checked against the line's end, and
// digits are accumulated directly instead of through std::from_chars
// (libstdc++ 12: ~86 instructions per call). Measured with callgrind on 4 mice at 1 kHz:
// ~680 → ~350 instructions per event line (the whole reader: 3,790 → 2,470
// per frame, open_recording included); reusing the stamp of the previous
// line when its bytes repeat (`stamp`, 64 % of the lines) and inlining
// FrameAssembler::push: the reader 2,470 → 2,150 per frame.
//
// `terminated`: the byte at `end` is readable and ends the line ('\n' or
// '\r', which also stops every loop), so the ']' need not be looked for
// first (with LineReader::next() inline: 2,150 → 2,030 per frame).
bool parse_event_numbers_fast(const char*& p_io, const char* end, bool terminated, std::int64_t (&v)[5],
                              StampPrefix& stamp) {
  const char* p = p_io;
  const char* const line = p;
  if (!terminated && !std::memchr(p, ']', static_cast<std::size_t>(end - p))) return false;
  int first = 0;
  // Same bytes as the last stamp prefix (compared 16 bytes at a time, masked
  // to its length; the line holds 16 bytes here): the same two numbers.
  if (stamp.len > 0 && end - p >= 16) {
    if constexpr (std::endian::native == std::endian::little) {
      const std::uint64_t diff = ((load8(p) ^ load8(stamp.bytes)) & stamp.mask0) |
                                 ((load8(p + 8) ^ load8(stamp.bytes + 8)) & stamp.mask1);
      if (diff == 0) {
        v[0] = stamp.sec;
        v[1] = stamp.usec;
        p += stamp.len;
        first = 2;
      }
    }
  }
  for (int i = first; i < 5; ++i) {
    while (*p == ' ' || *p == '\t') ++p;
    const bool negative = *p == '-';
    if (negative) ++p;
    const char* const digits = p;
    std::uint64_t n = 0;
    while (static_cast<unsigned>(*p - '0') < 10u) n = n * 10 + static_cast<unsigned>(*p++ - '0');
    if (p == digits || p - digits > 18) return false;  // no number, or one that may overflow
    v[i] = negative ? -static_cast<std::int64_t>(n) : static_cast<std::int64_t>(n);
    while (*p == ' ' || *p == '\t') ++p;
    if (*p != (i < 4 ? ',' : ']')) return false;
    ++p;
    if (i == 1) {  // remember this line's stamp prefix
      const std::size_t len = static_cast<std::size_t>(p - line);
      stamp.len = len <= 16 ? len : 0;
      if (stamp.len > 0) {
        std::memcpy(stamp.bytes, line, len);
        stamp.mask0 = len >= 8 ? ~0ull : (1ull << (8 * len)) - 1;
        stamp.mask1 = len >= 16 ? ~0ull : len > 8 ? (1ull << (8 * (len - 8))) - 1 : 0;
        stamp.sec = v[0];
        stamp.usec = v[1];
      }
    }
  }
  p_io = p;
  return true;
}

// The general form of parse_event_numbers_fast: any number std::from_chars
// takes; returns why the line is malformed, or nullptr.
const char* parse_event_numbers(const char*& p, const char* end, std::int64_t (&v)[5]) {
  for (int i = 0; i < 5; ++i) {
    skip_spaces(p, end);
    const auto n = parse_int<std::int64_t>(p, end);
    if (!n) return "malformed event line (expected [sec, usec, type, code, value])";
    v[i] = *n;
    skip_spaces(p, end);
    if (p == end || *p != (i < 4 ? ',' : ']')) return "malformed event line (expected [sec, usec, type, code, value])";
    ++p;
  }
  return nullptr;
}

// Parses "sec, usec, type, code, value]" (after "- [") with an optional
// trailing "# comment"; returns why it is wrong, or nullptr. `terminated`:
// see parse_event_numbers_fast.
const char* parse_event(std::string_view s, bool terminated, EvdevEvent& ev, StampPrefix& stamp) {
  const char* p = s.data();
  const char* end = p + s.size();
  std::int64_t v[5];
  if (!parse_event_numbers_fast(p, end, terminated, v, stamp)) {
    stamp.len = 0;
    p = s.data();
    if (const char* why = parse_event_numbers(p, end, v)) return why;
  }
  skip_spaces(p, end);
  if (p != end && *p != '#') return "unexpected text after an event";
  if (const char* why = invalid_event_reason(v[0], v[1], v[2], v[3], v[4])) return why;
  ev.sec = v[0];
  ev.usec = v[1];
  ev.type = static_cast<std::uint16_t>(v[2]);
  ev.code = static_cast<std::uint16_t>(v[3]);
  ev.value = static_cast<std::int32_t>(v[4]);
  return nullptr;
}

// "# odomice: device_removed at 12.345678" (written by RecordingWriter).
std::optional<std::pair<FrameKind, std::int64_t>> parse_marker(std::string_view rest) {
  constexpr std::string_view prefix = "# odomice: ";
  if (!rest.starts_with(prefix)) return std::nullopt;
  rest.remove_prefix(prefix.size());
  FrameKind kind;
  if (rest.starts_with("device_added at "))
    kind = FrameKind::device_added, rest.remove_prefix(16);
  else if (rest.starts_with("device_removed at "))
    kind = FrameKind::device_removed, rest.remove_prefix(18);
  else
    return std::nullopt;
  const char* p = rest.data();
  const char* end = p + rest.size();
  const auto sec = parse_int<std::int64_t>(p, end);
  if (!sec || p == end || *p != '.') return std::nullopt;
  ++p;
  const auto usec = parse_int<std::int64_t>(p, end);
  if (!usec || invalid_event_reason(*sec, *usec, 0, 0, 0)) return std::nullopt;
  return std::pair{kind, *sec * 1'000'000 + *usec};
}

class LibinputCursor final : public FrameCursor {
 public:
  LibinputCursor(std::unique_ptr<LineReader> reader, DeviceIndex device)
      : reader_(std::move(reader)), asm_(device), device_(device) {}

  Result<bool> next(Frame& out) override {
    if (done_) return false;
    Line ln;
    while (reader_->next(ln)) {
      const std::string_view s = ln.text;
      const std::size_t col = leading_spaces(s);
      const std::string_view rest = s.substr(col);
      if (rest.empty()) continue;
      if (rest[0] == '-') {
        if (rest.size() >= 3 && rest[1] == ' ' && rest[2] == '[') {
          if (!in_evdev_) continue;
          EvdevEvent ev;
          // A line with its '\n' is followed by it (or by "\r\n") in the buffer.
          if (const char* why = parse_event(rest.substr(3), ln.has_newline, ev, stamp_)) {
            if (!ln.has_newline) return cut_off(out, ln.number, true);
            return parse_error(reader_->path(), ln.number, why);
          }
          if (auto f = asm_.push(ev)) return emit(out, *f, ln.number);
          continue;
        }
        // An entry of the events list: "- evdev:", "- libinput:", "- hid:".
        if (item_col_ == npos) item_col_ = col;
        if (col == item_col_) in_evdev_ = rest == "- evdev:" || rest.starts_with("- evdev: ");
        continue;
      }
      if (rest[0] == '#') {
        if (const auto m = parse_marker(rest)) return emit(out, asm_.marker(m->first, m->second), ln.number);
        continue;
      }
      // A second key of the current entry (libinput writes "libinput:" beside
      // "evdev:" in one entry when it records libinput events).
      if (item_col_ != npos && col == item_col_ + 2)
        in_evdev_ = rest == "evdev:" || rest.starts_with("evdev: ");
    }
    if (reader_->failed()) return reader_->error();
    return cut_off(out, ln.number, false);
  }

 private:
  Result<bool> emit(Frame& out, const Frame& f, std::uint64_t line) {
    if (asm_.backwards() && !warned_backwards_) {
      warned_backwards_ = true;
      log_warning(at_line(reader_->path(), line,
                          "timestamps of device " + std::to_string(device_) +
                              " go backwards; clamped to keep time order"));
    }
    out = f;
    return true;
  }

  Result<bool> cut_off(Frame& out, std::uint64_t line, bool cut_line) {
    done_ = true;
    const auto f = asm_.finish(cut_line);
    if (!f) return false;
    log_warning(at_line(reader_->path(), line,
                        "recording ends in the middle of a frame of device " + std::to_string(device_) +
                            "; that frame is dropped"));
    out = *f;
    return true;
  }

  std::unique_ptr<LineReader> reader_;
  FrameAssembler asm_;
  DeviceIndex device_;
  StampPrefix stamp_;
  std::size_t item_col_ = npos;
  bool in_evdev_ = false;
  bool done_ = false;
  bool warned_backwards_ = false;
};

class EmptyCursor final : public FrameCursor {
 public:
  Result<bool> next(Frame&) override { return false; }
};

}  // namespace

Result<std::unique_ptr<Source>> open_libinput_recording(const std::string& path) {
  auto scanned = scan_headers(path);
  if (!scanned) return std::move(scanned).error();
  std::vector<DeviceInfo> infos;
  std::vector<std::unique_ptr<FrameCursor>> cursors;
  // Smaller buffers when there are many devices keep the total bounded
  // (64 devices × 256 KiB = 16 MiB at most).
  const std::size_t buffer_bytes = scanned->size() <= 8 ? (1u << 20) : (256u << 10);
  for (std::size_t i = 0; i < scanned->size(); ++i) {
    DeviceSection& d = (*scanned)[i];
    infos.push_back(d.info);
    if (!d.has_events || d.events_end <= d.events_begin) {
      cursors.push_back(std::make_unique<EmptyCursor>());
      continue;
    }
    auto reader = LineReader::open(d.file, d.events_begin, d.events_end, d.events_line, buffer_bytes);
    if (!reader) return std::move(reader).error();
    cursors.push_back(std::make_unique<LibinputCursor>(std::move(*reader), static_cast<DeviceIndex>(i)));
  }
  return std::unique_ptr<Source>(
      new MergedSource(std::move(infos), std::move(cursors), "recording " + base_name(path)));
}

std::optional<int> parse_mouse_dpi(std::string_view value) {
  const char* p = value.data();
  const char* end = p + value.size();
  std::optional<int> dpi;
  while (p < end) {
    if (*p == ' ') {
      ++p;
      continue;
    }
    bool is_default = false;
    if (*p == '*') {
      is_default = true;
      ++p;
    }
    const auto d = parse_int<int>(p, end);
    if (!d || *d <= 0) return std::nullopt;
    if (p < end && *p == '@') {  // "@rate": validated, not used
      ++p;
      const auto rate = parse_int<int>(p, end);
      if (!rate || *rate <= 0) return std::nullopt;
    }
    if (p < end && *p != ' ') return std::nullopt;
    dpi = *d;
    if (is_default) break;
  }
  return dpi;
}

std::string at_line(const std::string& path, std::uint64_t line, std::string_view what) {
  return path + ":" + std::to_string(line) + ": " + std::string(what);
}

std::string base_name(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace odomice::recording
