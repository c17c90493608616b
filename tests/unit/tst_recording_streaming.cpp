// SPDX-License-Identifier: MIT
// The reader streams: reading a ~50 MB recording must not grow the process's
// peak resident memory by more than a small, file-length-independent bound.
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>

#include "odomice/recording.hpp"
#include "peak_memory.hpp"

using namespace odomice;

namespace {

using odomice::test::proc_status_kib;
using odomice::test::reset_peak_rss;

}  // namespace

class TestRecordingStreaming : public QObject {
  Q_OBJECT
 private slots:
  void fifty_megabytes_in_constant_memory() {
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("big.yaml")).toStdString();
    std::vector<DeviceInfo> devices(3);
    for (int i = 0; i < 3; ++i) {
      devices[i].name = "mouse " + std::to_string(i);
      devices[i].phys = "usb-0000:00:14.0-" + std::to_string(i + 1) + "/input0";
      devices[i].port = port_from_phys(devices[i].phys);
    }
    long long sum_x = 0, sum_y = 0, frames = 0;
    {
      auto w = RecordingWriter::create(path, devices);
      QVERIFY(w.ok());
      std::int64_t t = 0;
      while (frames < 210000) {  // ≈ 250 bytes per frame → ≈ 52 MB
        t += 333;
        const Frame f{t, DeviceIndex(frames % 3), FrameKind::motion, int(frames % 17) - 8, int(frames % 13) - 6};
        QVERIFY((*w)->write(f).ok());
        sum_x += f.dx;
        sum_y += f.dy;
        ++frames;
      }
      QVERIFY((*w)->close().ok());
    }
    const qint64 bytes = QFileInfo(QString::fromStdString(path)).size();
    QVERIFY2(bytes > 45'000'000, qPrintable(QString::number(bytes)));

    const bool reset = reset_peak_rss();
    const long rss_before = proc_status_kib("VmRSS");
    const long hwm_before = proc_status_kib("VmHWM");
    QVERIFY(rss_before > 0 && hwm_before > 0);
    long long got_x = 0, got_y = 0, got_frames = 0;
    {
      auto src = open_recording(path);
      QVERIFY(src.ok());
      std::array<Frame, 256> batch;
      for (;;) {
        auto n = (*src)->read(batch);
        QVERIFY2(n.ok(), n.ok() ? "" : n.error().message.c_str());
        if (*n == 0) break;
        for (std::size_t i = 0; i < *n; ++i) {
          got_x += batch[i].dx;
          got_y += batch[i].dy;
        }
        got_frames += static_cast<long long>(*n);
      }
    }
    const long hwm_after = proc_status_kib("VmHWM");
    QCOMPARE(got_frames, frames);
    QCOMPARE(got_x, sum_x);
    QCOMPARE(got_y, sum_y);
    // Bound: the reader holds one 1 MiB buffer per device plus one for the
    // pre-scan (≈ 4 MiB here) and a little bookkeeping; 20 MB leaves room
    // for allocator slack yet is < half the file, so reading the file into
    // memory (or any per-line/per-frame growth) fails this test.
    const long growth_kb = hwm_after - (reset ? rss_before : hwm_before);
    qInfo("file %.1f MB, peak RSS growth %.1f MB (hwm reset: %s)", bytes / 1e6, growth_kb / 1024.0,
          reset ? "yes" : "no");
    QVERIFY2(growth_kb < 20 * 1024, qPrintable(QStringLiteral("peak RSS grew by %1 kB").arg(growth_kb)));
  }
};

QTEST_GUILESS_MAIN(TestRecordingStreaming)
#include "tst_recording_streaming.moc"
