// SPDX-License-Identifier: MIT
// recording_writer.cpp — writes libinput-record YAML v1, as `libinput record` lays it out.
//
// Layout and why: libinput gives every device its own `events:` section,
// printing the first device live and the others on exit. We do the same:
// device 0's header and events stream straight into PATH; devices 1.. are
// spooled, header first, to sidecar files PATH.devN.part that flush()
// flushes with the main file and close() appends to it (then deletes). A
// crash therefore loses nothing flushed: the reader takes devices 1.. from
// the spools when PATH lists fewer than its `ndevices` (libinput_reader.cpp),
// and `cat PATH PATH.dev1.part ...` is the same recording. Besides
// libinput's keys we add `phys:` under `evdev:` (ignored by libinput's
// tools, read back by ours) and write device_added / device_removed markers
// as comments "# odomice: device_removed at S.U".
// Timestamps are written as given (the live recorder subtracts its start).
#include <sys/utsname.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>

#include "odomice/recording.hpp"

namespace odomice {
namespace {

constexpr std::size_t kFileBufferBytes = 1 << 20;

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + '"';
}

// A node path is written plainly when it is safe YAML as-is (like libinput).
std::string node_scalar(std::string_view s) {
  if (s.empty()) return "\"\"";
  for (const char c : s) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' ||
                      c == '_' || c == '.' || c == '-';
    if (!safe) return quoted(s);
  }
  return std::string(s);
}

std::string hex(unsigned v) {
  char b[16];
  const auto r = std::to_chars(b, b + sizeof b, v, 16);
  return std::string(b, r.ptr);
}

std::string os_release() {
  std::ifstream f("/etc/os-release");
  if (!f) f.open("/usr/lib/os-release");
  std::string line, id, version;
  auto unq = [](std::string v) {
    if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'')) v = v.substr(1, v.size() - 2);
    return v;
  };
  while (std::getline(f, line)) {
    if (line.starts_with("ID=")) id = unq(line.substr(3));
    if (line.starts_with("VERSION_ID=")) version = unq(line.substr(11));
  }
  if (id.empty()) return "unknown";
  return id + ":" + version;
}

void append_padded(std::string& out, std::int64_t v, int width) {
  char b[24];
  const auto r = std::to_chars(b, b + sizeof b, v);
  const int n = static_cast<int>(r.ptr - b);
  if (n < width) out.append(static_cast<std::size_t>(width - n), ' ');
  out.append(b, r.ptr);
}

// One event line exactly as libinput-record prints it:
// "    - [%3lu, %6u, %3d, %3d, %7d] # <description>\n"
void append_event(std::string& out, std::int64_t t_us, int type, int code, std::int32_t value,
                  std::string_view desc) {
  out += "    - [";
  append_padded(out, t_us / 1'000'000, 3);
  out += ", ";
  append_padded(out, t_us % 1'000'000, 6);
  out += ", ";
  append_padded(out, type, 3);
  out += ", ";
  append_padded(out, code, 3);
  out += ", ";
  append_padded(out, value, 7);
  out += "] # ";
  out += desc;
}

}  // namespace

struct RecordingWriter::Impl {
  struct Device {
    std::FILE* fp = nullptr;
    std::string spool_path;  // empty for device 0 (the main file)
    std::int64_t last_syn_ms = 0;
  };
  std::string path;
  std::vector<Device> devices;
  std::string line;  // scratch, reused for every frame
  bool closed = false;

  Status io_failure(const std::string& which, std::string_view what) const {
    return Error{Errc::io_error, which + ": " + std::string(what) + ": " + std::strerror(errno)};
  }

  std::string header() const {
    std::string h;
    h += "# libinput record\n";
    h += "# written by odomice (libinput-record format, plus evdev 'phys')\n";
    h += "version: 1\n";
    h += "ndevices: " + std::to_string(devices.size()) + "\n";
    h += "libinput:\n  version: \"unknown\"\n  git: \"unknown\"\n";
    utsname u{};
    const std::string kernel = ::uname(&u) == 0 ? u.release : "unknown";
    h += "system:\n  os: " + quoted(os_release()) + "\n  kernel: " + quoted(kernel) + "\n  dmi: \"unknown\"\n";
    h += "devices:\n";
    return h;
  }

  static std::string description(const DeviceInfo& d) {
    std::string s;
    s += "- node: " + node_scalar(d.node) + "\n";
    s += "  evdev:\n";
    s += "    # Name: " + d.name + "\n";
    char id[160];
    std::snprintf(id, sizeof id, "    # ID: bus 0x%04x%svendor 0x%04x product 0x%04x version 0x%04x\n",
                  d.bustype, d.bustype == 3 ? " (usb) " : " ", d.vendor, d.product, d.version);
    s += id;
    s += "    # Supported Events:\n";
    s += "    # Event type 0 (EV_SYN)\n";
    s += "    # Event type 1 (EV_KEY)\n";
    s += "    #   Event code 272 (BTN_LEFT)\n";
    s += "    #   Event code 273 (BTN_RIGHT)\n";
    s += "    #   Event code 274 (BTN_MIDDLE)\n";
    s += "    # Event type 2 (EV_REL)\n";
    s += "    #   Event code 0 (REL_X)\n";
    s += "    #   Event code 1 (REL_Y)\n";
    s += "    #   Event code 8 (REL_WHEEL)\n";
    s += "    # Properties:\n";
    s += "    name: " + quoted(d.name) + "\n";
    s += "    id: [" + std::to_string(d.bustype) + ", " + std::to_string(d.vendor) + ", " +
         std::to_string(d.product) + ", " + std::to_string(d.version) + "]\n";
    s += "    codes:\n";
    s += "      0: [0, 1, 2, 3] # EV_SYN\n";
    s += "      1: [272, 273, 274] # EV_KEY\n";
    s += "      2: [0, 1, 8] # EV_REL\n";
    s += "    properties: []\n";
    s += "    phys: " + quoted(d.phys) + "\n";
    s += "  udev:\n";
    s += "    properties:\n";
    s += "    - ID_INPUT=1\n";
    s += "    - ID_INPUT_MOUSE=1\n";
    if (!d.port.empty())
      s += "    - LIBINPUT_DEVICE_GROUP=" + hex(d.bustype) + "/" + hex(d.vendor) + "/" + hex(d.product) + ":" +
           d.port + "\n";
    if (d.mouse_dpi) s += "    - MOUSE_DPI=" + std::to_string(*d.mouse_dpi) + "\n";
    s += "  events:\n";
    return s;
  }

  void append_syn(Device& d, std::int64_t t_us, int code, const char* name) {
    const std::int64_t ms = t_us / 1000;
    const std::int64_t dt = ms - d.last_syn_ms;
    d.last_syn_ms = ms;
    char desc[80];
    std::snprintf(desc, sizeof desc, "------------ %s (0) ---------- %+lldms\n", name, static_cast<long long>(dt));
    append_event(line, t_us, 0, code, 0, desc);
  }

  void append_rel(std::int64_t t_us, int code, std::int32_t value) {
    char desc[80];
    std::snprintf(desc, sizeof desc, "EV_REL / %-20s %6d\n", code == 0 ? "REL_X" : "REL_Y", value);
    append_event(line, t_us, 2, code, value, desc);
  }
};

Result<std::unique_ptr<RecordingWriter>> RecordingWriter::create(const std::string& path,
                                                                 const std::vector<DeviceInfo>& devices) {
  if (devices.empty() || devices.size() > kRecordingMaxDevices)
    return Error{Errc::invalid_argument, path + ": a recording needs 1.." + std::to_string(kRecordingMaxDevices) +
                                             " devices, got " + std::to_string(devices.size())};
  std::unique_ptr<RecordingWriter> w(new RecordingWriter());
  w->impl_ = std::make_unique<Impl>();
  Impl& im = *w->impl_;
  im.path = path;
  im.devices.resize(devices.size());
  for (std::size_t i = 0; i < devices.size(); ++i) {
    Impl::Device& d = im.devices[i];
    const std::string file = i == 0 ? path : path + ".dev" + std::to_string(i) + ".part";
    if (i > 0) d.spool_path = file;
    d.fp = std::fopen(file.c_str(), i == 0 ? "w" : "w+");
    if (!d.fp) {
      const Status s = im.io_failure(file, "cannot create");
      im.closed = true;  // nothing to append: the destructor only cleans up
      return s.error();
    }
    std::setvbuf(d.fp, nullptr, _IOFBF, i == 0 ? kFileBufferBytes : kFileBufferBytes / 4);
    std::string text = (i == 0 ? im.header() : std::string()) + Impl::description(devices[i]);
    if (std::fwrite(text.data(), 1, text.size(), d.fp) != text.size()) {
      const Status s = im.io_failure(file, "write failed");
      im.closed = true;
      return s.error();
    }
  }
  return w;
}

RecordingWriter::~RecordingWriter() {
  if (!impl_) return;
  if (!impl_->closed) (void)close();
  for (auto& d : impl_->devices) {
    if (d.fp) std::fclose(d.fp);
    if (!d.spool_path.empty()) ::unlink(d.spool_path.c_str());
  }
}

Status RecordingWriter::write(const Frame& frame) {
  Impl& im = *impl_;
  if (im.closed) return Error{Errc::invalid_argument, im.path + ": write after close"};
  if (frame.device >= im.devices.size())
    return Error{Errc::invalid_argument, im.path + ": frame of device " + std::to_string(frame.device) +
                                             " but the recording has " + std::to_string(im.devices.size())};
  if (frame.t_us < 0 || frame.t_us / 1'000'000 > 1'000'000'000'000)
    return Error{Errc::invalid_argument, im.path + ": frame timestamp " + std::to_string(frame.t_us) +
                                             " µs cannot be written (negative or too large)"};
  Impl::Device& d = im.devices[frame.device];
  im.line.clear();
  switch (frame.kind) {
    case FrameKind::motion:
      im.line += "  - evdev:\n";
      if (frame.dx != 0 || frame.dy == 0) im.append_rel(frame.t_us, 0, frame.dx);  // keep a zero frame
      if (frame.dy != 0) im.append_rel(frame.t_us, 1, frame.dy);
      im.append_syn(d, frame.t_us, 0, "SYN_REPORT");
      break;
    case FrameKind::dropped:
      im.line += "  - evdev:\n";
      im.append_syn(d, frame.t_us, 3, "SYN_DROPPED");
      im.append_syn(d, frame.t_us, 0, "SYN_REPORT");
      break;
    case FrameKind::device_added:
    case FrameKind::device_removed: {
      char b[96];
      std::snprintf(b, sizeof b, "  # odomice: %s at %lld.%06lld\n", to_string(frame.kind),
                    static_cast<long long>(frame.t_us / 1'000'000), static_cast<long long>(frame.t_us % 1'000'000));
      im.line += b;
      break;
    }
  }
  if (std::fwrite(im.line.data(), 1, im.line.size(), d.fp) != im.line.size())
    return im.io_failure(d.spool_path.empty() ? im.path : d.spool_path, "write failed");
  return {};
}

Status RecordingWriter::flush() {
  Impl& im = *impl_;
  if (im.closed) return {};
  for (auto& d : im.devices)
    if (std::fflush(d.fp) != 0) return im.io_failure(d.spool_path.empty() ? im.path : d.spool_path, "flush failed");
  return {};
}

Status RecordingWriter::close() {
  Impl& im = *impl_;
  if (im.closed) return {};
  im.closed = true;
  std::FILE* main = im.devices[0].fp;
  Status result;
  auto fail = [&](const std::string& which, std::string_view what) {
    if (result) result = im.io_failure(which, what);
  };
  // Append each spooled device section, in device order, to the main file.
  std::unique_ptr<char[]> buf(new char[kFileBufferBytes]);
  for (std::size_t i = 1; i < im.devices.size(); ++i) {
    Impl::Device& d = im.devices[i];
    if (std::fflush(d.fp) != 0 || std::fseek(d.fp, 0, SEEK_SET) != 0) {
      fail(d.spool_path, "cannot rewind spool file");
      continue;
    }
    std::size_t n;
    while ((n = std::fread(buf.get(), 1, kFileBufferBytes, d.fp)) > 0)
      if (std::fwrite(buf.get(), 1, n, main) != n) fail(im.path, "write failed");
    if (std::ferror(d.fp)) fail(d.spool_path, "read failed");
  }
  if (std::fflush(main) != 0) fail(im.path, "flush failed");
  if (::fsync(fileno(main)) != 0) fail(im.path, "fsync failed");
  if (std::fclose(main) != 0) fail(im.path, "close failed");
  im.devices[0].fp = nullptr;
  // Spool files are deleted only once their content is safely in the main file.
  for (std::size_t i = 1; i < im.devices.size(); ++i) {
    std::fclose(im.devices[i].fp);
    im.devices[i].fp = nullptr;
    if (result) ::unlink(im.devices[i].spool_path.c_str());
  }
  if (!result)
    for (auto& d : im.devices) d.spool_path.clear();  // keep them for recovery
  return result;
}

}  // namespace odomice
