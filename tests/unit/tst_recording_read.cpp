// SPDX-License-Identifier: MIT
// Reading real and realistic recordings: the shared evemu files (expected
// numbers computed here from the raw text, independently of the reader) and
// a hand-written 2-device `libinput record` fixture.
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <map>

#include "odomice/log.hpp"
#include "odomice/recording.hpp"

using namespace odomice;

namespace {

const QString kData = QStringLiteral(ODOMICE_TEST_DATA_DIR);

struct Loaded {
  std::vector<DeviceInfo> devices;
  std::vector<Frame> frames;
};

// Pulls every frame, in small batches so batch boundaries are exercised.
Result<Loaded> load_all(const QString& path) {
  auto src = open_recording(path.toStdString());
  if (!src) return std::move(src).error();
  Loaded out;
  out.devices = (*src)->devices();
  std::array<Frame, 7> batch;
  for (;;) {
    auto n = (*src)->read(batch);
    if (!n) return std::move(n).error();
    if (*n == 0) break;
    out.frames.insert(out.frames.end(), batch.begin(), batch.begin() + static_cast<std::ptrdiff_t>(*n));
  }
  if (!(*src)->at_end()) return Error{Errc::internal, "read() returned 0 but at_end() is false"};
  return out;
}

// TEXT written as FILE_NAME into a fresh temporary folder, then loaded as
// load_all() does (the folder goes; the frames are in memory by then).
Result<Loaded> load_text(const char* file_name, const char* text) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QString::fromLatin1(file_name));
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(text) < 0)
    return Error{Errc::io_error, "cannot write " + path.toStdString()};
  f.close();
  return load_all(path);
}

// The truth for an evemu .events file, from its text alone: REL_X/REL_Y sums
// are sums of the "0002 0000|0001 v" lines; a motion frame is a SYN_REPORT
// line preceded (since the previous SYN_REPORT) by at least one of them.
struct EvemuTruth {
  qint64 sum_x = 0, sum_y = 0;
  int frames = 0;
  qint64 first_t_us = -1, last_t_us = -1;
};

EvemuTruth evemu_truth(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) qFatal("cannot open %s", qPrintable(path));
  static const QRegularExpression re(QStringLiteral(R"(^E: (\d+)\.(\d{6}) ([0-9a-f]{4}) ([0-9a-f]{4}) (-?\d+))"));
  EvemuTruth t;
  bool rel = false;
  while (!f.atEnd()) {
    const QString line = QString::fromLatin1(f.readLine());
    const auto m = re.match(line);
    if (!m.hasMatch()) continue;
    const QString type = m.captured(3), code = m.captured(4);
    const qint64 v = m.captured(5).toLongLong();
    if (type == QLatin1String("0002") && code == QLatin1String("0000")) t.sum_x += v, rel = true;
    if (type == QLatin1String("0002") && code == QLatin1String("0001")) t.sum_y += v, rel = true;
    if (type == QLatin1String("0000") && code == QLatin1String("0000")) {
      if (rel) {
        ++t.frames;
        const qint64 us = m.captured(1).toLongLong() * 1000000 + m.captured(2).toLongLong();
        if (t.first_t_us < 0) t.first_t_us = us;
        t.last_t_us = us;
      }
      rel = false;
    }
  }
  return t;
}

}  // namespace

class TestRecordingRead : public QObject {
  Q_OBJECT
 private slots:
  void evemu_files_data() {
    QTest::addColumn<QString>("stem");
    QTest::addColumn<int>("bus");
    QTest::addColumn<int>("vendor");
    QTest::addColumn<int>("product");
    QTest::addColumn<QString>("name");
    // Constants from `awk` over the raw files (see the awk one-liner in the
    // report); evemu_truth() recomputes them from the text as a second check.
    QTest::addColumn<qint64>("sum_x");
    QTest::addColumn<qint64>("sum_y");
    QTest::addColumn<int>("frames");
    QTest::newRow("saitek") << QStringLiteral("whot-evemu-devices__Saitek_Cyborg_R.A.T.5_Mouse") << 0x03 << 0x06a3
                            << 0x0cc3 << QStringLiteral("Saitek Cyborg R.A.T.5 Mouse") << qint64(-111) << qint64(-13)
                            << 796;
    QTest::newRow("ps2") << QStringLiteral("whot-evemu-devices__PS2_Generic_Mouse") << 0x11 << 0x02 << 0x01
                         << QStringLiteral("PS/2 Generic Mouse") << qint64(-5424) << qint64(-929) << 2707;
  }
  void evemu_files() {
    QFETCH(QString, stem);
    QFETCH(int, bus);
    QFETCH(int, vendor);
    QFETCH(int, product);
    QFETCH(QString, name);
    QFETCH(qint64, sum_x);
    QFETCH(qint64, sum_y);
    QFETCH(int, frames);
    const QString events = kData + QStringLiteral("/evemu/") + stem + QStringLiteral(".events");
    const EvemuTruth truth = evemu_truth(events);
    QCOMPARE(truth.sum_x, sum_x);
    QCOMPARE(truth.sum_y, sum_y);
    QCOMPARE(truth.frames, frames);

    // Both ways in: the .events path and the .desc path.
    for (const QString& path : {events, kData + QStringLiteral("/evemu/") + stem + QStringLiteral(".desc")}) {
      auto loaded = load_all(path);
      QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().message.c_str());
      QCOMPARE(loaded->devices.size(), std::size_t(1));
      const DeviceInfo& d = loaded->devices[0];
      QCOMPARE(QString::fromStdString(d.name), name);
      QCOMPARE(int(d.bustype), bus);
      QCOMPARE(d.reports_rel_xy, std::optional<bool>(true));  // "B: 02 03 ...": REL_X and REL_Y
      QCOMPARE(int(d.vendor), vendor);
      QCOMPARE(int(d.product), product);
      QVERIFY(d.port.empty());  // evemu has no phys
      QVERIFY(!d.mouse_dpi);
      qint64 sx = 0, sy = 0;
      int n = 0;
      std::int64_t prev = INT64_MIN;
      for (const Frame& f : loaded->frames) {
        QCOMPARE(f.kind, FrameKind::motion);
        QCOMPARE(int(f.device), 0);
        QVERIFY(f.t_us >= prev);
        prev = f.t_us;
        sx += f.dx;
        sy += f.dy;
        ++n;
      }
      // Counts are integers: exact equality, no tolerance.
      QCOMPARE(sx, truth.sum_x);
      QCOMPARE(sy, truth.sum_y);
      QCOMPARE(n, truth.frames);
      QCOMPARE(qint64(loaded->frames.front().t_us), truth.first_t_us);
      QCOMPARE(qint64(loaded->frames.back().t_us), truth.last_t_us);
    }
  }

  void evemu_single_file_1_3() {
    // A 1.3-style single file: header then events, comments in between.
    auto loaded = load_text("m.evemu",
        "# EVEMU 1.3\n# Kernel: 6.1.0\n# Input device name: \"Test Mouse\"\n"
        "N: Test Mouse\nI: 0003 046d c077 0111\nP: 00 00 00 00 00 00 00 00\n"
        "B: 00 0b 00 00 00 00 00 00 00\nB: 02 03 01 00 00 00 00 00 00\n"
        "################################\n#      Waiting for events      #\n"
        "################################\n"
        "E: 0.000001 0002 0000 0003\t# EV_REL / REL_X                3\n"
        "E: 0.000001 0002 0001 -002\t# EV_REL / REL_Y               -2\n"
        "E: 0.000001 0000 0000 0000\t# ------------ SYN_REPORT (0) ---------- +0ms\n"
        "E: 0.008123 0002 0000 -005\n"
        "E: 0.008123 0000 0000 0000\n");
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().message.c_str());
    QCOMPARE(QString::fromStdString(loaded->devices[0].name), QStringLiteral("Test Mouse"));
    QCOMPARE(int(loaded->devices[0].product), 0xc077);
    const std::vector<Frame> want{{1, 0, FrameKind::motion, 3, -2}, {8123, 0, FrameKind::motion, -5, 0}};
    QVERIFY(loaded->frames == want);
  }

  void libinput_two_devices() {
    std::vector<std::string> warnings;
    set_log_handler([&](LogLevel, std::string_view m) { warnings.emplace_back(m); });
    auto loaded = load_all(kData + QStringLiteral("/recordings/two_mice_libinput.yaml"));
    set_log_handler({});
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().message.c_str());
    QVERIFY2(warnings.empty(), warnings.empty() ? "" : warnings.front().c_str());

    QCOMPARE(loaded->devices.size(), std::size_t(2));
    const DeviceInfo& a = loaded->devices[0];
    QCOMPARE(a.node, std::string("/dev/input/event5"));
    QCOMPARE(a.name, std::string("Logitech USB Optical Mouse"));
    QCOMPARE(int(a.bustype), 3);
    QCOMPARE(int(a.vendor), 0x046d);
    QCOMPARE(int(a.product), 0xc077);
    QCOMPARE(int(a.version), 0x0111);
    QVERIFY(a.phys.empty());
    QCOMPARE(a.port, std::string("usb-0000:00:14.0-1"));  // from LIBINPUT_DEVICE_GROUP
    QCOMPARE(a.mouse_dpi, std::optional<int>(1000));       // "1000@125"
    QCOMPARE(a.reports_rel_xy, std::optional<bool>(true));  // codes 2: [0, 1, 8, 11]
    const DeviceInfo& b = loaded->devices[1];
    QCOMPARE(b.node, std::string("/dev/input/event7"));
    QCOMPARE(b.name, std::string("PixArt USB Optical Mouse"));
    QCOMPARE(int(b.vendor), 0x093a);
    QCOMPARE(b.port, std::string("usb-0000:00:14.0-2"));
    QCOMPARE(b.mouse_dpi, std::optional<int>(800));  // "400 *800 1600@1000": the starred one

    // The fixture's frames, merged by time (tie at 8012 µs: device 0 first).
    // Button-only and wheel-only frames are skipped; REL_X 7 after
    // SYN_DROPPED (up to its SYN_REPORT) is discarded.
    const std::vector<Frame> want{
        {0, 0, FrameKind::motion, 2, -1},         {4000, 1, FrameKind::motion, 1, 1},
        {8012, 0, FrameKind::motion, 3, 0},       {8012, 1, FrameKind::motion, -2, 0},
        {12000, 1, FrameKind::motion, 0, -3},     {24031, 0, FrameKind::motion, -5, 4},
        {40050, 0, FrameKind::dropped, 0, 0},     {500000, 1, FrameKind::motion, 4, 4},
        {1002000, 0, FrameKind::motion, 0, 10},   {1006000, 1, FrameKind::motion, 10, -10},
        {1010000, 0, FrameKind::motion, 1, 1},
    };
    QCOMPARE(loaded->frames.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      const Frame& g = loaded->frames[i];
      QVERIFY2(g == want[i], qPrintable(QStringLiteral("frame %1: got t=%2 dev=%3 kind=%4 (%5,%6)")
                                            .arg(i)
                                            .arg(g.t_us)
                                            .arg(g.device)
                                            .arg(QString::fromLatin1(to_string(g.kind)))
                                            .arg(g.dx)
                                            .arg(g.dy)));
    }
    // Sums as the CLI's `info` would print them (hand-added from the fixture).
    std::map<int, std::pair<qint64, qint64>> sums;
    int dropped = 0;
    for (const Frame& f : loaded->frames) {
      sums[f.device].first += f.dx;
      sums[f.device].second += f.dy;
      dropped += f.kind == FrameKind::dropped;
    }
    QCOMPARE(sums[0], std::make_pair(qint64(1), qint64(14)));
    QCOMPARE(sums[1], std::make_pair(qint64(13), qint64(-8)));
    QCOMPARE(dropped, 1);
  }

  void phys_takes_precedence_over_device_group() {
    // Also: a UTF-8 BOM, a comment after "events:", deeper indentation.
    auto loaded = load_text("p.yaml",
        "\xEF\xBB\xBFversion: 1\nndevices: 1\ndevices:\n  - node: /dev/input/event3\n    evdev:\n"
        "      name: 'It''s a mouse'\n      id: [3, 1, 2, 3]\n      phys: \"usb-0000:00:14.0-4/input0\"\n"
        "    udev:\n      properties:\n        - LIBINPUT_DEVICE_GROUP=3/1/2:usb-0000:00:14.0-9\n"
        "    events:  # the frames\n      - evdev:\n          - [1, 5, 2, 1, -4]\n          - [1, 5, 0, 0, 0]\n");
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().message.c_str());
    QCOMPARE(loaded->devices[0].name, std::string("It's a mouse"));
    QCOMPARE(loaded->devices[0].phys, std::string("usb-0000:00:14.0-4/input0"));
    QCOMPARE(loaded->devices[0].port, std::string("usb-0000:00:14.0-4"));
    QVERIFY(!loaded->devices[0].mouse_dpi);
    // Deeper indentation than libinput's own (valid YAML) still parses.
    const std::vector<Frame> want{{1000005, 0, FrameKind::motion, 0, -4}};
    QVERIFY(loaded->frames == want);
  }
};

QTEST_GUILESS_MAIN(TestRecordingRead)
#include "tst_recording_read.moc"
