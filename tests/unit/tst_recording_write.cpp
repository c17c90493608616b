// SPDX-License-Identifier: MIT
// RecordingWriter: round trip through our reader, libinput's own tools
// accept the file, spooling/flush semantics.
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <random>

#include "odomice/recording.hpp"

using namespace odomice;

namespace {

Result<std::vector<Frame>> read_frames(const std::string& path, std::vector<DeviceInfo>* devices = nullptr) {
  auto src = open_recording(path);
  if (!src) return std::move(src).error();
  if (devices) *devices = (*src)->devices();
  std::vector<Frame> out;
  std::array<Frame, 64> batch;
  for (;;) {
    auto n = (*src)->read(batch);
    if (!n) return std::move(n).error();
    if (*n == 0) break;
    out.insert(out.end(), batch.begin(), batch.begin() + static_cast<std::ptrdiff_t>(*n));
  }
  return out;
}

std::vector<DeviceInfo> three_mice() {
  std::vector<DeviceInfo> d(3);
  d[0] = {"/dev/input/event5", "Logitech USB Optical Mouse", "usb-0000:00:14.0-1/input0", "usb-0000:00:14.0-1",
          3, 0x046d, 0xc077, 0x0111, 1000};
  d[1] = {"/dev/input/event7", "PixArt \"Gaming\" Mouse \\ v2", "usb-0000:00:14.0-2.1/input0",
          "usb-0000:00:14.0-2.1", 3, 0x093a, 0x2510, 0x0111, std::nullopt};
  // No phys (e.g. from an evemu import): the port travels in LIBINPUT_DEVICE_GROUP.
  d[2] = {"", "Sim mouse 3", "", "sim-3", 6, 1, 2, 3, 400};
  return d;
}

// Interleaved per-device streams at different polling rates with jitter,
// merged in time order; a few dropped markers and device markers.
std::vector<Frame> interleaved_frames(int per_device) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> counts(-40, 40);
  std::uniform_int_distribution<int> jitter(-150, 150);
  std::vector<Frame> all;
  const std::int64_t period_us[3] = {8000, 1000, 4000};
  for (DeviceIndex d = 0; d < 3; ++d) {
    std::int64_t t = 1'000'000 + 137 * d;
    for (int i = 0; i < per_device; ++i) {
      t += period_us[d] + jitter(rng);
      Frame f{t, d, FrameKind::motion, counts(rng), counts(rng)};
      if (i % 97 == 50) f = Frame{t, d, FrameKind::dropped, 0, 0};
      if (d == 2 && i == per_device / 2) f = Frame{t, d, FrameKind::device_removed, 0, 0};
      if (d == 2 && i == per_device / 2 + 1) f = Frame{t, d, FrameKind::device_added, 0, 0};
      all.push_back(f);
    }
  }
  // The reader's documented order: time, then device index.
  std::stable_sort(all.begin(), all.end(),
                   [](const Frame& a, const Frame& b) { return a.t_us != b.t_us ? a.t_us < b.t_us : a.device < b.device; });
  return all;
}

}  // namespace

class TestRecordingWrite : public QObject {
  Q_OBJECT
 private slots:
  void round_trip_three_devices() {
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("rt.yaml")).toStdString();
    const auto devices = three_mice();
    const auto frames = interleaved_frames(2000);
    {
      auto w = RecordingWriter::create(path, devices);
      QVERIFY2(w.ok(), w.ok() ? "" : w.error().message.c_str());
      for (const Frame& f : frames) QVERIFY((*w)->write(f).ok());
      QVERIFY((*w)->close().ok());
    }
    // Spool files are gone after close().
    QVERIFY(!QFile::exists(QString::fromStdString(path + ".dev1.part")));
    QVERIFY(!QFile::exists(QString::fromStdString(path + ".dev2.part")));

    std::vector<DeviceInfo> got_devices;
    auto got = read_frames(path, &got_devices);
    QVERIFY2(got.ok(), got.ok() ? "" : got.error().message.c_str());
    // Every field, including the quoted name and dpi; the file declares each
    // device's REL_X/REL_Y codes, which reading back reports.
    std::vector<DeviceInfo> expected = devices;
    for (DeviceInfo& d : expected) d.reports_rel_xy = true;
    QVERIFY(got_devices == expected);
    QCOMPARE(got->size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i)
      QVERIFY2((*got)[i] == frames[i], qPrintable(QStringLiteral("frame %1 differs").arg(i)));
  }

  void zero_motion_frame_survives() {
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("z.yaml")).toStdString();
    const std::vector<Frame> frames{{5, 0, FrameKind::motion, 0, 0}, {9, 0, FrameKind::motion, 0, 3}};
    auto w = RecordingWriter::create(path, {three_mice()[0]});
    QVERIFY(w.ok());
    for (const Frame& f : frames) QVERIFY((*w)->write(f).ok());
    QVERIFY((*w)->close().ok());
    auto got = read_frames(path);
    QVERIFY(got.ok());
    QVERIFY(*got == frames);
  }

  void flush_makes_data_readable_and_spools_hold_other_devices() {
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("live.yaml")).toStdString();
    auto w = RecordingWriter::create(path, three_mice());
    QVERIFY(w.ok());
    QVERIFY((*w)->write({100, 0, FrameKind::motion, 1, 2}).ok());
    QVERIFY((*w)->write({200, 1, FrameKind::motion, 3, 4}).ok());
    QVERIFY((*w)->flush().ok());
    // While recording: device 0 is in the main file, device 1 in its spool.
    QFile main(QString::fromStdString(path));
    QVERIFY(main.open(QIODevice::ReadOnly));
    const QByteArray m = main.readAll();
    QVERIFY(m.contains("- [  0,    100,   2,   0,       1] # EV_REL / REL_X"));
    QVERIFY(!m.contains("PixArt"));
    QFile spool(QString::fromStdString(path + ".dev1.part"));
    QVERIFY(spool.open(QIODevice::ReadOnly));
    const QByteArray s = spool.readAll();
    QVERIFY(s.startsWith("- node: /dev/input/event7\n"));
    QVERIFY(s.contains("- [  0,    200,   2,   1,       4] # EV_REL / REL_Y"));
    const std::vector<Frame> want{{100, 0, FrameKind::motion, 1, 2}, {200, 1, FrameKind::motion, 3, 4}};
    // The main file alone lists 1 of 3 devices: the reader takes the
    // others from the spools beside it (a crash now loses nothing flushed).
    std::vector<DeviceInfo> devices;
    auto partial = read_frames(path, &devices);
    QVERIFY2(partial.ok(), partial.ok() ? "" : partial.error().message.c_str());
    QCOMPARE(devices.size(), std::size_t(3));
    QCOMPARE(devices[1].port, std::string("usb-0000:00:14.0-2.1"));
    QVERIFY(*partial == want);
    // Concatenating the parts is the same recording.
    const QString joined = QString::fromStdString(path + ".joined.yaml");
    QFile j(joined);
    QVERIFY(j.open(QIODevice::WriteOnly));
    j.write(m);
    j.write(s);
    QFile s2(QString::fromStdString(path + ".dev2.part"));
    QVERIFY(s2.open(QIODevice::ReadOnly));
    j.write(s2.readAll());
    j.close();
    auto got = read_frames(joined.toStdString());
    QVERIFY2(got.ok(), got.ok() ? "" : got.error().message.c_str());
    QVERIFY(*got == want);
    QVERIFY((*w)->close().ok());
    QVERIFY((*w)->write({300, 0, FrameKind::motion, 1, 1}).error().code == Errc::invalid_argument);
  }

  void rejects_bad_frames() {
    QTemporaryDir dir;
    auto w = RecordingWriter::create(dir.filePath(QStringLiteral("b.yaml")).toStdString(), {three_mice()[0]});
    QVERIFY(w.ok());
    QCOMPARE((*w)->write({5, 1, FrameKind::motion, 1, 1}).error().code, Errc::invalid_argument);
    QCOMPARE((*w)->write({-5, 0, FrameKind::motion, 1, 1}).error().code, Errc::invalid_argument);
    QCOMPARE(RecordingWriter::create(dir.filePath(QStringLiteral("e.yaml")).toStdString(), {}).error().code,
             Errc::invalid_argument);
    const auto r = RecordingWriter::create("/nonexistent-dir/x.yaml", {three_mice()[0]});
    QVERIFY(!r.ok());
    QVERIFY(r.error().message.find("/nonexistent-dir/x.yaml") != std::string::npos);
  }

  void libinput_analyze_accepts_three_devices() {
    const QString libinput = QStandardPaths::findExecutable(QStringLiteral("libinput"));
    if (libinput.isEmpty()) QSKIP("libinput (libinput-tools) is not installed");
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("an.yaml")).toStdString();
    {
      auto w = RecordingWriter::create(path, three_mice());
      QVERIFY(w.ok());
      for (const Frame& f : interleaved_frames(300)) QVERIFY((*w)->write(f).ok());
      QVERIFY((*w)->close().ok());
    }
    QProcess p;
    // The tool is `#!/usr/bin/env python3` and needs the system's
    // python3-libevdev / python3-yaml: put the system python first on PATH
    // (a user's pyenv/venv python would lack them).
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("PATH"), QStringLiteral("/usr/bin:/bin:") + env.value(QStringLiteral("PATH")));
    p.setProcessEnvironment(env);
    p.start(libinput, {QStringLiteral("analyze"), QStringLiteral("recording"), QString::fromStdString(path)});
    QVERIFY(p.waitForFinished(60000));
    const QByteArray out = p.readAllStandardOutput();
    const QByteArray err = p.readAllStandardError();
    if (err.contains("No module named")) QSKIP(qPrintable(QStringLiteral("python modules missing: ") + QString::fromLocal8Bit(err)));
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, err.constData());
    // It tabulates device 0's REL_X / REL_Y columns.
    QVERIFY2(out.contains("X |") && out.contains("Y"), out.left(400).constData());
  }
};

QTEST_GUILESS_MAIN(TestRecordingWrite)
#include "tst_recording_write.moc"
