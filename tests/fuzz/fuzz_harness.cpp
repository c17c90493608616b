// SPDX-License-Identifier: MIT
#include "fuzz_harness.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string_view>
#include <vector>

#include "odomice/calibration_file.hpp"
#include "odomice/recording.hpp"

namespace odomice::fuzz {
namespace {

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz harness: contract broken: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// One private directory per process (several fuzzers may run at once).
const std::string& scratch_dir() {
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string templ = std::string(base && *base ? base : "/tmp") + "/odomice-fuzz-XXXXXX";
    if (!::mkdtemp(templ.data())) broken("cannot create a temporary directory");
    return templ;
  }();
  return dir;
}

void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) broken("cannot create " + path);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) broken("cannot write " + path);
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
}

void check_message(const Error& e, const std::string& path) {
  if (e.message.empty()) broken("empty error message");
  if (e.message.find('\n') != std::string::npos) broken("multi-line error message: " + e.message);
  if (e.message.find(path) == std::string::npos && e.message.find(".desc") == std::string::npos)
    broken("error message does not name the file: " + e.message);
}

// Opens `path` and reads it to the end, checking the Source contract.
Outcome read_all(const std::string& path) {
  Outcome out;
  auto opened = open_recording(path);
  if (!opened) {
    check_message(opened.error(), path);
    out.error = opened.error().message;
    return out;
  }
  out.accepted = true;
  Source& src = **opened;
  const std::size_t ndev = src.devices().size();
  if (ndev == 0 || ndev > kRecordingMaxDevices) broken("device count out of bounds: " + std::to_string(ndev));
  std::vector<std::int64_t> last_t(ndev, INT64_MIN);
  std::int64_t last_any = INT64_MIN;
  std::vector<Frame> buf(97);  // odd size: reads end mid-way through internal buffers
  for (;;) {
    auto n = src.read(std::span<Frame>(buf));
    if (!n) {
      check_message(n.error(), path);
      out.error = n.error().message;
      auto again = src.read(std::span<Frame>(buf));
      if (again) broken("read() succeeded after an error");
      return out;
    }
    if (*n == 0) {
      if (!src.at_end()) broken("read() returned 0 before the end");
      return out;
    }
    if (*n > buf.size()) broken("read() returned more frames than asked");
    for (std::size_t i = 0; i < *n; ++i) {
      const Frame& f = buf[i];
      if (f.device >= ndev) broken("frame names device " + std::to_string(f.device));
      if (f.t_us < last_t[f.device]) broken("time of one device went backwards");
      if (f.t_us < last_any) broken("recording frames out of time order");
      if (f.kind != FrameKind::motion && (f.dx != 0 || f.dy != 0)) broken("a marker carries counts");
      last_t[f.device] = f.t_us;
      last_any = f.t_us;
    }
    out.frames += *n;
  }
}

bool finite_within(double v, double limit) { return std::isfinite(v) && std::fabs(v) <= limit; }

}  // namespace

Outcome run_libinput_record(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_dir() + "/input.yaml";
  write_file(path, data, size);
  return read_all(path);
}

// A first byte of 'P' splits the rest at the first "\n%%\n" into an old-style
// .desc + .events pair; anything else is one .evemu file.
Outcome run_evemu(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  if (!all.empty() && all[0] == 'P') {
    const std::string_view rest = all.substr(1);
    const auto sep = rest.find("\n%%\n");
    const std::string_view desc = rest.substr(0, sep);
    const std::string_view events = sep == std::string_view::npos ? std::string_view{} : rest.substr(sep + 4);
    const std::string base = scratch_dir() + "/pair";
    write_file(base + ".desc", reinterpret_cast<const std::uint8_t*>(desc.data()), desc.size());
    write_file(base + ".events", reinterpret_cast<const std::uint8_t*>(events.data()), events.size());
    return read_all(base + ".events");
  }
  const std::string path = scratch_dir() + "/input.evemu";
  write_file(path, data, size);
  return read_all(path);
}

Outcome run_calibration(const std::uint8_t* data, std::size_t size) {
  Outcome out;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string origin = "fuzz.json";
  auto cal = parse_calibration(text, origin);
  if (!cal) {
    check_message(cal.error(), origin);
    out.error = cal.error().message;
    return out;
  }
  out.accepted = true;
  if (cal->mice.empty() || cal->mice.size() > kCalibrationMaxMice) broken("mouse count out of bounds");
  for (const MouseModel& m : cal->mice) {
    if (!finite_within(m.theta_rad, kCalibrationMaxAbsThetaRad)) broken("theta_rad out of bounds");
    if (!finite_within(m.position_m.x, kCalibrationMaxAbsPositionM) ||
        !finite_within(m.position_m.y, kCalibrationMaxAbsPositionM))
      broken("position_m out of bounds");
    for (const double c : {m.counts_per_m.x, m.counts_per_m.y})
      if (!(c >= kCalibrationMinCountsPerM && c <= kCalibrationMaxCountsPerM)) broken("counts_per_m out of bounds");
  }
  const std::string again = serialize_calibration(*cal);
  auto reparsed = parse_calibration(again, origin);
  if (!reparsed) broken("a saved calibration does not load back: " + reparsed.error().message);
  if (reparsed->mice.size() != cal->mice.size() || reparsed->surface != cal->surface)
    broken("serialize -> parse changed the calibration");
  for (std::size_t i = 0; i < cal->mice.size(); ++i) {
    const MouseModel& a = cal->mice[i];
    const MouseModel& b = reparsed->mice[i];
    if (!(a.device == b.device) || a.theta_rad != b.theta_rad || !(a.position_m == b.position_m) ||
        !(a.counts_per_m == b.counts_per_m))
      broken("serialize -> parse changed mice[" + std::to_string(i) + "]");
  }
  return out;
}

}  // namespace odomice::fuzz
