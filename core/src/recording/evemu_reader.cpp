// SPDX-License-Identifier: MIT
// evemu_reader.cpp — evemu recordings (`evemu-record` output), one device.
//
// Format 1.3 (one .evemu file) and the old 1.2 pair (.desc + .events):
//   # EVEMU 1.3            comments start with '#'
//   N: <name>              I: <bus> <vendor> <product> <version>  (hex)
//   P:/B:/A:/L:/S: ...     properties, bits, absinfo, leds, switches: ignored
//   E: <sec>.<usec> <type> <code> <value>   type/code hex, value decimal
// Line-oriented and streaming like the libinput reader. evemu files carry
// no phys, so the device's port stays empty.
#include <cstring>

#include "frame_assembler.hpp"
#include "line_reader.hpp"
#include "merged_source.hpp"
#include "odomice/log.hpp"
#include "readers.hpp"
#include "text_scan.hpp"

namespace odomice::recording {
namespace {

bool is_header_line(std::string_view s) {
  if (s.size() < 2 || s[1] != ':') return false;
  switch (s[0]) {
    case 'N': case 'I': case 'P': case 'B': case 'A': case 'L': case 'S': return true;
    default: return false;
  }
}

// "E: 1329846856.201613 0002 0001 -1" (optionally "# comment" after it).
const char* parse_evemu_event(std::string_view s, EvdevEvent& ev) {
  constexpr const char* kMalformed = "malformed evemu event (expected E: SEC.USEC TYPE CODE VALUE)";
  const char* p = s.data() + 2;  // after "E:"
  const char* end = s.data() + s.size();
  skip_spaces(p, end);
  const auto sec = parse_int<std::int64_t>(p, end);
  if (!sec || p == end || *p != '.') return kMalformed;
  ++p;
  // evemu prints %06u; like its sscanf("%lu.%06u") we take up to 6 digits.
  const char* usec_start = p;
  const auto usec = parse_int<std::int64_t>(p, end);
  if (!usec || *usec < 0) return kMalformed;
  if (p - usec_start > 6) return "event microseconds not in [0, 999999]";
  std::int64_t v[3];
  for (int i = 0; i < 3; ++i) {
    if (p == end || (*p != ' ' && *p != '\t')) return kMalformed;
    skip_spaces(p, end);
    const auto n = parse_int<std::int64_t>(p, end, i < 2 ? 16 : 10);
    if (!n) return kMalformed;
    v[i] = *n;
  }
  skip_spaces(p, end);
  if (p != end && *p != '#') return "unexpected text after an event";
  if (const char* why = invalid_event_reason(*sec, *usec, v[0], v[1], v[2])) return why;
  ev.sec = *sec;
  ev.usec = *usec;
  ev.type = static_cast<std::uint16_t>(v[0]);
  ev.code = static_cast<std::uint16_t>(v[1]);
  ev.value = static_cast<std::int32_t>(v[2]);
  return nullptr;
}

class EvemuCursor final : public FrameCursor {
 public:
  explicit EvemuCursor(std::unique_ptr<LineReader> reader) : reader_(std::move(reader)), asm_(0) {}

  Result<bool> next(Frame& out) override {
    if (done_) return false;
    Line ln;
    while (reader_->next(ln)) {
      const std::string_view s = trim(ln.text);
      if (s.empty() || s[0] == '#') continue;
      if (s.starts_with("E:")) {
        EvdevEvent ev;
        if (const char* why = parse_evemu_event(s, ev)) {
          if (!ln.has_newline) return cut_off(out, ln.number, true);
          return parse_error(reader_->path(), ln.number, why);
        }
        if (auto f = asm_.push(ev)) {
          if (asm_.backwards() && !warned_backwards_) {
            warned_backwards_ = true;
            log_warning(at_line(reader_->path(), ln.number, "timestamps go backwards; clamped to keep time order"));
          }
          out = *f;
          return true;
        }
        continue;
      }
      if (is_header_line(s)) continue;
      if (!ln.has_newline) return cut_off(out, ln.number, true);
      return parse_error(reader_->path(), ln.number, "unexpected line in an evemu recording");
    }
    if (reader_->failed()) return reader_->error();
    return cut_off(out, ln.number, false);
  }

 private:
  Result<bool> cut_off(Frame& out, std::uint64_t line, bool cut_line) {
    done_ = true;
    const auto f = asm_.finish(cut_line);
    if (!f) return false;
    log_warning(at_line(reader_->path(), line, "recording ends in the middle of a frame; that frame is dropped"));
    out = *f;
    return true;
  }

  std::unique_ptr<LineReader> reader_;
  FrameAssembler asm_;
  bool done_ = false;
  bool warned_backwards_ = false;
};

struct EvemuHeader {
  DeviceInfo info;
  bool have_name = false;
  bool have_id = false;
  std::uint64_t events_begin = 0;  // offset of the first E: line (same-file case)
  std::uint64_t events_line = 1;
};

Result<EvemuHeader> scan_header(const std::string& path) {
  auto opened = LineReader::open(path);
  if (!opened) return std::move(opened).error();
  LineReader& reader = **opened;
  EvemuHeader h;
  Line ln;
  bool any = false;
  while (reader.next(ln)) {
    const std::string_view s = trim(ln.text);
    if (s.empty()) continue;
    if (std::memchr(s.data(), '\0', s.size()))
      return parse_error(path, ln.number, "binary data (not an evemu recording)");
    any = true;
    if (s[0] == '#') continue;
    if (s.starts_with("E:")) {
      h.events_begin = ln.offset;
      h.events_line = ln.number;
      return h;
    }
    if (!is_header_line(s)) return parse_error(path, ln.number, "unexpected line in an evemu description");
    if (s[0] == 'N') {
      h.info.name = std::string(trim(s.substr(2)));
      h.have_name = true;
    } else if (s[0] == 'I') {
      const char* p = s.data() + 2;
      const char* end = s.data() + s.size();
      std::uint16_t id[4];
      for (auto& v : id) {
        skip_spaces(p, end);
        const auto n = parse_int<std::int64_t>(p, end, 16);
        if (!n || *n < 0 || *n > 0xffff) return parse_error(path, ln.number, "malformed I: line (expected 4 hex ids)");
        v = static_cast<std::uint16_t>(*n);
      }
      skip_spaces(p, end);
      if (p != end) return parse_error(path, ln.number, "malformed I: line (expected 4 hex ids)");
      h.info.bustype = id[0];
      h.info.vendor = id[1];
      h.info.product = id[2];
      h.info.version = id[3];
      h.have_id = true;
    } else if (s[0] == 'B') {
      // "B: TT BB BB ...": the event-code bitmask of event type TT (hex),
      // byte 0 holding codes 0-7. EV_REL's REL_X and REL_Y are bits 0 and 1.
      const char* p = s.data() + 2;
      const char* end = s.data() + s.size();
      skip_spaces(p, end);
      const auto type = parse_int<std::int64_t>(p, end, 16);
      skip_spaces(p, end);
      const auto bits = parse_int<std::int64_t>(p, end, 16);
      if (!type || !bits) return parse_error(path, ln.number, "malformed B: line (expected hex type and bytes)");
      if (!h.info.reports_rel_xy) h.info.reports_rel_xy = false;
      if (*type == 2 && (*bits & 0x3) == 0x3) h.info.reports_rel_xy = true;
    }
  }
  if (reader.failed()) return reader.error();
  if (!any) return parse_error(path, 1, "file is empty");
  h.events_begin = LineReader::kToEof;  // no events in this file
  return h;
}

}  // namespace

Result<std::unique_ptr<Source>> open_evemu_recording(const std::string& desc_path, const std::string& events_path) {
  auto header = scan_header(desc_path);
  if (!header) return std::move(header).error();
  if (!header->have_name) return parse_error(desc_path, 1, "missing 'N:' (device name) in the evemu description");
  if (!header->have_id) return parse_error(desc_path, 1, "missing 'I:' (device ids) in the evemu description");
  std::vector<std::unique_ptr<FrameCursor>> cursors;
  std::uint64_t begin = 0, line = 1;
  if (desc_path == events_path) {
    begin = header->events_begin;
    line = header->events_line;
  }
  if (begin != LineReader::kToEof) {
    auto reader = LineReader::open(events_path, begin, LineReader::kToEof, line);
    if (!reader) return std::move(reader).error();
    cursors.push_back(std::make_unique<EvemuCursor>(std::move(*reader)));
  }
  std::vector<DeviceInfo> infos{header->info};
  if (cursors.empty()) {
    struct Empty final : FrameCursor {
      Result<bool> next(Frame&) override { return false; }
    };
    cursors.push_back(std::make_unique<Empty>());
  }
  return std::unique_ptr<Source>(
      new MergedSource(std::move(infos), std::move(cursors), "recording " + base_name(events_path)));
}

}  // namespace odomice::recording
