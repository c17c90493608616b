// SPDX-License-Identifier: MIT
// Bad input: every broken recording gives a typed error whose message names
// the file and line, never a crash; a cut-off final frame is a warning and
// the frames before it are kept.
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "odomice/log.hpp"
#include "odomice/recording.hpp"

using namespace odomice;

namespace {

// A valid one-device recording; {EVENTS} is replaced by the test's lines.
const QByteArray kHead =
    "# libinput record\n"      // 1
    "version: 1\n"             // 2
    "ndevices: 1\n"            // 3
    "libinput:\n"              // 4
    "  version: \"1.22.1\"\n"  // 5
    "devices:\n"               // 6
    "- node: /dev/input/event5\n"  // 7
    "  evdev:\n"               // 8
    "    name: \"Mouse\"\n"    // 9
    "    id: [3, 1133, 49271, 273]\n"  // 10
    "  events:\n"              // 11
    "  - evdev:\n"             // 12
    "    - [  0,   1000,   2,   0,       4] # EV_REL / REL_X 4\n"  // 13
    "    - [  0,   1000,   0,   0,       0] # SYN_REPORT\n"        // 14
    "  - evdev:\n";            // 15
// Line 16 is the first line a row appends.

struct Outcome {
  bool opened_ok = false;
  std::vector<Frame> frames;
  std::optional<Error> error;
};

Outcome load(const QString& path) {
  Outcome o;
  auto src = open_recording(path.toStdString());
  if (!src) {
    o.error = src.error();
    return o;
  }
  o.opened_ok = true;
  std::array<Frame, 16> batch;
  for (int guard = 0; guard < 1000000; ++guard) {
    auto n = (*src)->read(batch);
    if (!n) {
      o.error = n.error();
      // The contract: after an error, read() keeps returning it.
      auto again = (*src)->read(batch);
      if (again.ok()) o.error = Error{Errc::internal, "error not sticky"};
      return o;
    }
    if (*n == 0) return o;
    o.frames.insert(o.frames.end(), batch.begin(), batch.begin() + static_cast<std::ptrdiff_t>(*n));
  }
  o.error = Error{Errc::internal, "read() never ended"};
  return o;
}

}  // namespace

class TestRecordingBadInput : public QObject {
  Q_OBJECT
 private slots:
  void bad_input_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("file_name");
    QTest::addColumn<int>("errc");          // -1: no error expected
    QTest::addColumn<QString>("where");     // expected in the message: ":LINE:" (after the file name)
    QTest::addColumn<QString>("what");      // expected words in the message (or in the warning)
    QTest::addColumn<int>("frames_before"); // frames delivered before the error / warning

    const int parse = int(Errc::parse_error);
    const QString yaml = QStringLiteral("r.yaml");
    QTest::newRow("empty") << QByteArray() << yaml << parse << ":1:" << "empty" << 0;
    QTest::newRow("binary") << QByteArray("\x7f" "ELF\x02\x01\x01\0\0\0\0\0\0\0\0\0\x03\0>\0", 20) << yaml << parse
                            << ":1:" << "binary" << 0;
    QTest::newRow("text, not a recording") << QByteArray("hello world\nthis is not yaml\n") << yaml << parse
                                           << ":1:" << "key: value" << 0;
    QTest::newRow("missing version") << QByteArray(kHead).replace("version: 1\n", "vers: 1\n") << yaml << parse
                                     << ":1:" << "version" << 0;
    QTest::newRow("wrong version") << QByteArray(kHead).replace("version: 1\n", "version: 2\n") << yaml
                                   << int(Errc::unsupported) << ":2:" << "version 2" << 0;
    QTest::newRow("ndevices mismatch") << QByteArray(kHead).replace("ndevices: 1", "ndevices: 2") << yaml << parse
                                       << ":3:" << "ndevices is 2" << 0;
    QTest::newRow("ndevices over the limit") << QByteArray(kHead).replace("ndevices: 1", "ndevices: 100000") << yaml
                                             << parse << ":3:" << "limit" << 0;
    QTest::newRow("bad id") << QByteArray(kHead).replace("[3, 1133, 49271, 273]", "[3, 1133]") << yaml << parse
                            << ":10:" << "id" << 0;
    QTest::newRow("tab indentation") << QByteArray(kHead).replace("  evdev:\n    name", "  evdev:\n\tname") << yaml
                                     << parse << ":9:" << "tab" << 0;
    QTest::newRow("malformed event") << kHead + "    - [  0,  x2000,   2,   0,  1]\n" << yaml << parse << ":16:"
                                     << "malformed event" << 1;
    QTest::newRow("event with 4 fields") << kHead + "    - [  0,  2000,   2,   0]\n" << yaml << parse << ":16:"
                                         << "malformed event" << 1;
    QTest::newRow("type out of range") << kHead + "    - [  0,  2000,  32,   0,  1]\n" << yaml << parse << ":16:"
                                       << "type out of range" << 1;
    QTest::newRow("code out of range") << kHead + "    - [  0,  2000,   2, 768,  1]\n" << yaml << parse << ":16:"
                                       << "code out of range" << 1;
    QTest::newRow("usec out of range") << kHead + "    - [  0, 1000000,   2,   0,  1]\n" << yaml << parse << ":16:"
                                       << "microseconds" << 1;
    QTest::newRow("negative sec") << kHead + "    - [ -1,  2000,   2,   0,  1]\n" << yaml << parse << ":16:"
                                  << "negative" << 1;
    QTest::newRow("value over int32") << kHead + "    - [  0,  2000,   2,   0, 2147483648]\n" << yaml << parse
                                      << ":16:" << "32 bits" << 1;
    QTest::newRow("huge number") << kHead + "    - [  0,  2000,   2,   0, 99999999999999999999999]\n" << yaml
                                 << parse << ":16:" << "malformed event" << 1;
    QTest::newRow("line too long") << kHead + "    - [" + QByteArray(70000, ' ') + "]\n" << yaml << parse
                                   << ":16:" << "longer than" << 0;  // found by the pre-scan, at open
    QTest::newRow("cut-off frame (no SYN_REPORT)")
        << kHead + "    - [  0,   2000,   2,   0,       5] # EV_REL / REL_X 5\n" << yaml << -1 << ":16:"
        << "middle of a frame" << 1;
    QTest::newRow("cut-off last line") << kHead + "    - [  0,   20" << yaml << -1 << ":16:" << "middle of a frame"
                                       << 1;
    QTest::newRow("timestamps backwards")
        << kHead + "    - [  0,    500,   2,   0,       5]\n    - [  0,    500,   0,   0,       0]\n" << yaml << -1
        << ":17:" << "backwards" << 1;
    QTest::newRow("evemu malformed E:") << QByteArray("# EVEMU 1.3\nN: m\nI: 0003 0001 0002 0003\n"
                                                      "E: 0.001000 0002 0000 4\nE: 0.001000 0000 0000 0\n"
                                                      "E: 0.000200 zz 0000 1\n")
                                        << QStringLiteral("m.evemu") << parse << ":6:" << "malformed evemu" << 1;
    QTest::newRow("evemu type out of range")
        << QByteArray("# EVEMU 1.3\nN: m\nI: 0003 0001 0002 0003\nE: 0.000100 0020 0000 1\n")
        << QStringLiteral("m.evemu") << parse << ":4:" << "type out of range" << 0;
    QTest::newRow("evemu without N:") << QByteArray("# EVEMU 1.3\nI: 0003 0001 0002 0003\nE: 0.000100 0002 0000 1\n")
                                      << QStringLiteral("m.evemu") << parse << ":1:" << "N:" << 0;
    QTest::newRow("evemu cut-off") << QByteArray("# EVEMU 1.3\nN: m\nI: 0003 0001 0002 0003\n"
                                                 "E: 0.001000 0002 0000 4\nE: 0.001000 0000 0000 0\nE: 0.0002")
                                   << QStringLiteral("m.evemu") << -1 << ":6:" << "middle of a frame" << 1;
  }

  void bad_input() {
    QFETCH(QByteArray, content);
    QFETCH(QString, file_name);
    QFETCH(int, errc);
    QFETCH(QString, where);
    QFETCH(QString, what);
    QFETCH(int, frames_before);
    QTemporaryDir dir;
    const QString path = dir.filePath(file_name);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content);
    f.close();

    std::vector<std::string> warnings;
    set_log_handler([&](LogLevel, std::string_view m) { warnings.emplace_back(m); });
    const Outcome o = load(path);
    set_log_handler({});

    if (errc < 0) {
      QVERIFY2(!o.error, o.error ? o.error->message.c_str() : "");
      QCOMPARE(warnings.size(), std::size_t(1));
      const QString w = QString::fromStdString(warnings[0]);
      QVERIFY2(w.startsWith(path + where) && w.contains(what), qPrintable(w));
      // Nothing before the damage is lost: the good frame(s), then (for a
      // cut-off) one dropped marker standing for the lost frame.
      QVERIFY(int(o.frames.size()) >= frames_before);
      QCOMPARE(o.frames[0], (Frame{1000, 0, FrameKind::motion, 4, 0}));
      if (what.contains(QLatin1String("middle"))) {
        QCOMPARE(int(o.frames.size()), frames_before + 1);
        QCOMPARE(o.frames.back().kind, FrameKind::dropped);
      } else {
        // backwards: clamped to the previous frame's time, order kept
        QCOMPARE(o.frames.back().t_us, std::int64_t(1000));
        QCOMPARE(o.frames.back().dx, 5);
      }
      return;
    }
    QVERIFY2(o.error, "an error was expected");
    QCOMPARE(int(o.error->code), errc);
    const QString m = QString::fromStdString(o.error->message);
    QVERIFY2(m.startsWith(path + where), qPrintable(m));
    QVERIFY2(m.contains(what), qPrintable(m));
    QVERIFY2(!m.contains(QLatin1Char('\n')), "one line");
    if (frames_before > 0 && file_name.endsWith(QLatin1String(".yaml"))) {
      QCOMPARE(int(o.frames.size()), frames_before);
      QCOMPARE(o.frames[0], (Frame{1000, 0, FrameKind::motion, 4, 0}));
    }
  }

  void missing_desc() {
    QTemporaryDir dir;
    const QString events = dir.filePath(QStringLiteral("m.events"));
    QFile f(events);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("E: 0.000100 0002 0000 1\n");
    f.close();
    auto src = open_recording(events.toStdString());
    QVERIFY(!src.ok());
    QCOMPARE(src.error().code, Errc::not_found);
    QVERIFY2(src.error().message.starts_with(dir.filePath(QStringLiteral("m.desc")).toStdString() + ":"),
             src.error().message.c_str());
    QVERIFY(src.error().message.find("m.events") != std::string::npos);
  }

  void missing_file() {
    auto src = open_recording("/nonexistent/x.yaml");
    QVERIFY(!src.ok());
    QCOMPARE(src.error().code, Errc::not_found);
    QVERIFY(src.error().message.starts_with("/nonexistent/x.yaml:"));
  }

  void garbage_never_crashes() {
    // Random bytes and random mutations of a valid file: any outcome but a
    // crash or a hang (this is the smoke version of the fuzz target).
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("g.yaml"));
    quint32 seed = 12345;
    auto rnd = [&] { return seed = seed * 1664525u + 1013904223u; };
    for (int round = 0; round < 300; ++round) {
      QByteArray c = kHead + "    - [  0,   2000,   2,   1,  -3]\n    - [  0,   2000,   0,   0,   0]\n";
      const int edits = 1 + int(rnd() % 6);
      for (int e = 0; e < edits; ++e) {
        const int at = int(rnd() % quint32(c.size()));
        switch (rnd() % 3) {
          case 0: c[at] = char(rnd() % 128 + 32 * (round % 2)); break;
          case 1: c.remove(at, int(rnd() % 8)); break;
          default: c.insert(at, char(" -[]:,#\n0123456789"[rnd() % 19])); break;
        }
      }
      QFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
      f.write(c);
      f.close();
      const Outcome o = load(path);
      if (o.error) QVERIFY(o.error->code != Errc::internal);
    }
  }
};

QTEST_GUILESS_MAIN(TestRecordingBadInput)
#include "tst_recording_bad_input.moc"
