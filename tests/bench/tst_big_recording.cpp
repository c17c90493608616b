// SPDX-License-Identifier: MIT
// A recording larger than 2 GiB (issue 8): streamed, in constant memory.
//
// Label `bench` (not in CI): the first run writes a 40-minute recording of
// 4 mice at 1 kHz (9.6 M frames, ~2.4 GB) to /tmp with RecordingWriter and
// keeps it while the PATH.meta beside it matches its size. Then:
//  1. open_recording + read in this process: every frame back, exact sums
//     per mouse, time order, and the peak RSS (VmHWM, reset through
//     /proc/self/clear_refs) grows by less than 32 MiB over the read.
//     The reader's buffers are 4 × 1 MiB; 32 MiB leaves room for the
//     allocator and still catches anything that keeps ~4 bytes per frame.
//  2. `odomice info --json` and `odomice track` on the file, as child
//     processes: exit 0, the right frame counts, and their peak RSS
//     (GNU time's %M) exceeds the same command on a 1-second recording
//     of the same mice by less than 32 MiB.
// The file's byte offsets pass 2^31, where a 32-bit offset would wrap.
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "odomice/calibration_file.hpp"
#include "odomice/recording.hpp"
#include "peak_memory.hpp"

using namespace odomice;

namespace {

constexpr std::size_t kMice = 4;
constexpr std::int64_t kPeriodUs = 1000;  // 1 kHz
constexpr std::int64_t kBigFrames = 40 * 60 * 1000;  // per mouse: 40 minutes
constexpr long kMaxGrowthKib = 32 * 1024;

// Frame k of mouse d: deterministic counts (never both zero), stamps 1 kHz
// with the mice a quarter period apart.
Frame frame(std::size_t d, std::int64_t k) {
  const int dx = static_cast<int>((k * 7 + static_cast<std::int64_t>(d)) % 23) - 11;
  const int dy = static_cast<int>((k * 5 + 3 * static_cast<std::int64_t>(d)) % 19) - 9;
  return Frame{1'000'000 + k * kPeriodUs + static_cast<std::int64_t>(d) * 250, static_cast<DeviceIndex>(d),
               FrameKind::motion, (dx == 0 && dy == 0) ? 1 : dx, dy};
}

std::vector<DeviceInfo> mice() {
  std::vector<DeviceInfo> devices(kMice);
  for (std::size_t d = 0; d < kMice; ++d) {
    devices[d].node = "/dev/input/event" + std::to_string(10 + d);
    devices[d].name = "Big Mouse " + std::to_string(d);
    devices[d].phys = "usb-0000:00:14.0-" + std::to_string(d + 1) + "/input0";
    devices[d].port = "usb-0000:00:14.0-" + std::to_string(d + 1);
    devices[d].bustype = 3;
    devices[d].vendor = 0x046d;
    devices[d].product = 0xc077;
  }
  return devices;
}

long long file_size(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? static_cast<long long>(st.st_size) : -1;
}

// Writes `frames` frames per mouse to `path` unless PATH.meta says it is there.
Status ensure_recording(const std::string& path, std::int64_t frames) {
  const std::string meta = path + ".meta";
  {
    std::ifstream in(meta);
    long long f = 0, bytes = 0;
    if (in >> f >> bytes && f == frames && bytes == file_size(path)) return {};
  }
  auto w = RecordingWriter::create(path, mice());
  if (!w) return std::move(w).error();
  for (std::int64_t k = 0; k < frames; ++k)
    for (std::size_t d = 0; d < kMice; ++d)
      if (Status s = (*w)->write(frame(d, k)); !s) return s;
  if (Status s = (*w)->close(); !s) return s;
  std::ofstream(meta) << frames << ' ' << file_size(path) << '\n';
  return {};
}


struct Child {
  int exit_code = -1;
  long max_rss_kib = -1;
  std::string out, err;
};

constexpr const char* kGnuTime = "/usr/bin/time";

// Runs ODOMICE_CLI ARGS under GNU time, stdout/stderr into files; its peak
// RSS as time's %M. Not wait4() here: posix_spawn's child shares this
// process's memory until exec, and Linux carries that high-water mark
// (this test's own, ~15 MiB) into the child's ru_maxrss; time's own fork
// is small.
Child run_cli(const std::vector<std::string>& args, const std::string& out_path) {
  Child c;
  const std::string err_path = out_path + ".err", rss_path = out_path + ".rss";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_s{kGnuTime, "-f", "%M", "-o", rss_path, ODOMICE_CLI};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kGnuTime, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return c;
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return c;
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const auto slurp = [](const std::string& p) {
    std::ifstream f(p);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
  };
  c.err = slurp(err_path);
  if (file_size(out_path) < (1 << 20)) c.out = slurp(out_path);
  std::string rss = slurp(rss_path);  // "[Command exited with non-zero status N\n]KIB\n"
  while (!rss.empty() && rss.back() == '\n') rss.pop_back();
  c.max_rss_kib = std::strtol(rss.c_str() + (rss.rfind('\n') == std::string::npos ? 0 : rss.rfind('\n') + 1),
                              nullptr, 10);
  return c;
}

std::string last_line(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  f.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  f.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  while (!tail.empty() && tail.back() == '\n') tail.pop_back();
  return tail.substr(tail.rfind('\n') + 1);
}

}  // namespace

class TestBigRecording : public QObject {
  Q_OBJECT
  const std::string big_ = "/tmp/odomice-big-recording-40min-4mice.yaml";
  const std::string small_ = "/tmp/odomice-big-recording-1s-4mice.yaml";

 private slots:
  void initTestCase() {
    QElapsedTimer t;
    t.start();
    const Status big = ensure_recording(big_, kBigFrames);
    QVERIFY2(big.ok(), big.ok() ? "" : big.error().message.c_str());
    const Status small = ensure_recording(small_, 1000);
    QVERIFY2(small.ok(), small.ok() ? "" : small.error().message.c_str());
    qInfo("big recording %s: %.2f GiB (%lld frames), ready after %.1f s", big_.c_str(),
          double(file_size(big_)) / double(1ull << 30), static_cast<long long>(kBigFrames * kMice),
          t.elapsed() / 1000.0);
    QVERIFY2(file_size(big_) > (1ll << 31), "the big recording must be larger than 2 GiB");
  }

  void reads_back_exactly_in_constant_memory() {
    std::array<long long, kMice> want_x{}, want_y{};
    for (std::int64_t k = 0; k < kBigFrames; ++k)
      for (std::size_t d = 0; d < kMice; ++d) {
        const Frame f = frame(d, k);
        want_x[d] += f.dx;
        want_y[d] += f.dy;
      }
    QVERIFY(odomice::test::reset_peak_rss());
    const long hwm_before = odomice::test::peak_rss_kib();
    QElapsedTimer t;
    t.start();
    auto src = open_recording(big_);
    QVERIFY2(src.ok(), src.ok() ? "" : src.error().message.c_str());
    QCOMPARE((*src)->devices().size(), kMice);
    std::array<long long, kMice> frames{}, x{}, y{};
    std::vector<Frame> buf(4096);
    std::int64_t last_t = 0;
    bool ordered = true;
    for (;;) {
      auto n = (*src)->read(buf);
      QVERIFY2(n.ok(), n.ok() ? "" : n.error().message.c_str());
      if (*n == 0) break;
      for (std::size_t i = 0; i < *n; ++i) {
        const Frame& f = buf[i];
        ordered = ordered && f.t_us >= last_t;
        last_t = f.t_us;
        ++frames[f.device];
        x[f.device] += f.dx;
        y[f.device] += f.dy;
      }
    }
    const double s = t.elapsed() / 1000.0;
    const long hwm_after = odomice::test::peak_rss_kib();
    qInfo("read %.2f GiB in %.1f s (%.0f MB/s); VmHWM %ld -> %ld KiB (+%ld)",
          double(file_size(big_)) / double(1ull << 30), s, double(file_size(big_)) / 1e6 / s, hwm_before,
          hwm_after, hwm_after - hwm_before);
    QVERIFY(ordered);
    for (std::size_t d = 0; d < kMice; ++d) {
      QCOMPARE(frames[d], static_cast<long long>(kBigFrames));
      QCOMPARE(x[d], want_x[d]);
      QCOMPARE(y[d], want_y[d]);
    }
    QVERIFY2(hwm_after - hwm_before < kMaxGrowthKib,
             qPrintable(QStringLiteral("VmHWM grew by %1 KiB").arg(hwm_after - hwm_before)));
  }

  void cli_info_and_track_stream_it() {
    if (::access(kGnuTime, X_OK) != 0) QSKIP("needs GNU time (Debian package `time`) to measure a child's peak RSS");
    const std::string out = "/tmp/odomice-big-recording-cli.out";
    // info: the small file's peak is the baseline.
    const Child info_small = run_cli({"info", "--json", small_}, out);
    QVERIFY2(info_small.exit_code == 0, info_small.err.c_str());
    QElapsedTimer t;
    t.start();
    const Child info = run_cli({"info", "--json", big_}, out);
    const double info_s = t.elapsed() / 1000.0;
    QVERIFY2(info.exit_code == 0, info.err.c_str());
    const QJsonArray devices = QJsonDocument::fromJson(QByteArray::fromStdString(info.out))
                                   .object()
                                   .value(QStringLiteral("devices"))
                                   .toArray();
    QCOMPARE(devices.size(), static_cast<qsizetype>(kMice));
    for (const auto& d : devices)
      QCOMPARE(d.toObject().value(QStringLiteral("frames")).toInteger(), static_cast<qint64>(kBigFrames));

    // track at 10 ms with the mice where a calibration puts them.
    Calibration cal;
    cal.surface = "big recording test";
    const auto devs = mice();
    for (std::size_t d = 0; d < kMice; ++d) {
      MouseModel m;
      m.device.port = devs[d].port;
      m.device.name = devs[d].name;
      m.theta_rad = 0.5 * static_cast<double>(d);
      m.position_m = Vec2{0.1 * std::cos(1.6 * static_cast<double>(d)), 0.1 * std::sin(1.6 * static_cast<double>(d))};
      m.counts_per_m = Vec2{31496.0, 31496.0};  // 800 DPI
      cal.mice.push_back(m);
    }
    const std::string cal_path = "/tmp/odomice-big-recording-cal.json";
    const Status saved = save_calibration(cal, cal_path);
    QVERIFY2(saved.ok(), saved.ok() ? "" : saved.error().message.c_str());
    const Child track_small = run_cli({"track", "--params", cal_path, small_}, out);
    QVERIFY2(track_small.exit_code == 0, track_small.err.c_str());
    t.restart();
    const Child track = run_cli({"track", "--params", cal_path, big_}, out);
    const double track_s = t.elapsed() / 1000.0;
    QVERIFY2(track.exit_code == 0, track.err.c_str());
    const std::string last = last_line(out);
    qInfo("odomice info: %.1f s, max RSS %ld KiB (1 s file: %ld); odomice track: %.1f s, max RSS %ld KiB "
          "(1 s file: %ld); last row %s",
          info_s, info.max_rss_kib, info_small.max_rss_kib, track_s, track.max_rss_kib, track_small.max_rss_kib,
          last.c_str());
    // The last row is at the end of the recording (40 min + 1 s start), finite.
    double t_s = 0, x_m = NAN, y_m = NAN;
    QVERIFY2(std::sscanf(last.c_str(), "%lf,%lf,%lf", &t_s, &x_m, &y_m) == 3, last.c_str());
    QVERIFY2(std::fabs(t_s - (1.0 + double(kBigFrames) * 1e-3)) < 0.02 && std::isfinite(x_m) && std::isfinite(y_m),
             last.c_str());
    QVERIFY2(info.max_rss_kib - info_small.max_rss_kib < kMaxGrowthKib,
             qPrintable(QStringLiteral("info: %1 vs %2 KiB").arg(info.max_rss_kib).arg(info_small.max_rss_kib)));
    QVERIFY2(track.max_rss_kib - track_small.max_rss_kib < kMaxGrowthKib,
             qPrintable(QStringLiteral("track: %1 vs %2 KiB").arg(track.max_rss_kib).arg(track_small.max_rss_kib)));
  }
};

QTEST_GUILESS_MAIN(TestBigRecording)
#include "tst_big_recording.moc"
