// SPDX-License-Identifier: MIT
// `odomice record` killed with SIGKILL mid-run (a laptop running flat is
// worse, but SIGKILL is the harshest a test can do): nothing that the
// recorder flushed may be lost, and the file must read back up to its last
// complete frame. Fake mice under umockdev-run (umockdev_bed.hpp).
//
// The recorder flushes at least every 500 ms (cmd_record.cpp): the test
// kills it once the file and its spools hold as many frames as were
// injected (0.4 s of motion), and the recording must then read back every
// one, exactly — SIGKILL leaves no chance to close or append anything. With
// several mice, devices 1.. are still in their spools REC.devN.part: the
// reader takes them from there by itself (with a warning). A kill can also
// land while stdio writes a full buffer mid-line; that cut is reproduced by
// truncating the killed file (or a spool) inside its last frame: the reader
// must then drop exactly that frame, with a warning naming the file.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <fstream>
#include <mutex>
#include <sstream>

#include "all_frames.hpp"
#include "fake_mouse.hpp"
#include "umockdev_bed.hpp"
#include "odomice/log.hpp"
#include "odomice/recording.hpp"

using namespace odomice;
using namespace odomice::test;

namespace {

std::string read_file(const QString& path) {
  std::ifstream f(path.toStdString(), std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Sums {
  std::vector<long long> frames, x, y;
  std::string error;
};

// Per device, the motion frames and their summed counts, over every frame
// the file holds up to its end or its first error.
Sums read_back(const std::string& path) {
  const AllFrames all = read_recording(path);
  Sums s;
  s.error = all.error;
  const std::size_t n = all.devices.size();
  s.frames.assign(n, 0);
  s.x.assign(n, 0);
  s.y.assign(n, 0);
  for (const Frame& f : all.frames) {
    if (f.kind != FrameKind::motion) continue;
    ++s.frames[f.device];
    s.x[f.device] += f.dx;
    s.y[f.device] += f.dy;
  }
  return s;
}

// Starts `odomice record -o REC`, waits until the file and its spools hold
// `frames` SYN_REPORTs (flushed, so on disk — a fixed sleep was flaky on a
// loaded machine), then SIGKILLs it; returns the shell's exit code (that of
// `wait`: 128 + 9 when the kill landed). Gives up waiting after 20 s.
int record_and_kill(const Bed& bed, const QString& rec, int frames, QByteArray* err) {
  const QString script =
      QStringLiteral("'%1' record -o '%2' & pid=$!; i=0; "
                     "while [ $(cat '%2' '%2'.dev*.part 2>/dev/null | grep -c SYN_REPORT) -lt %3 ] && [ $i -lt 200 ]; "
                     "do sleep 0.1; i=$((i+1)); done; kill -KILL $pid; wait $pid")
          .arg(QStringLiteral(ODOMICE_CLI), rec, QString::number(frames));
  const Run r = bed.run_shell(script, 60000);
  *err = r.err;
  return r.exit_code;
}

// The last frame of a recording's text (from its last "- evdev:" entry)
// cut after its first event line, before its SYN_REPORT: where a kill in
// the middle of a write leaves it.
std::size_t inside_last_frame(const std::string& text) {
  const auto last_entry = text.rfind("- evdev:");
  if (last_entry == std::string::npos) return std::string::npos;
  const auto first_event_end = text.find('\n', text.find("- [", last_entry));
  return first_event_end == std::string::npos ? first_event_end : first_event_end + 1;
}

class Warnings {
 public:
  Warnings() {
    set_log_handler([this](LogLevel, std::string_view m) {
      std::lock_guard lock(mutex_);
      text_ += std::string(m) + "\n";
    });
  }
  ~Warnings() { set_log_handler({}); }
  std::string text() {
    std::lock_guard lock(mutex_);
    return text_;
  }

 private:
  std::mutex mutex_;
  std::string text_;
};

FakeDevice mouse(int n) {
  return fake(n, "Mouse " + std::to_string(n), "usb-0000:00:14.0-" + std::to_string(n - 9) + "/input0");
}

}  // namespace

class TestFaultsRecord : public QObject {
  Q_OBJECT
 private slots:
  void sigkill_one_mouse_loses_nothing_flushed() {
    const std::vector<Injected> m{motion(200, 3)};
    const Bed bed({mouse(10)}, m);
    const QString rec = bed.path(QStringLiteral("killed.yaml"));
    QByteArray err;
    const int code = record_and_kill(bed, rec, m[0].frames, &err);
    QVERIFY2(code == 128 + 9, qPrintable(QString::number(code) + QLatin1Char(' ') + QString::fromUtf8(err)));
    QVERIFY2(!err.contains("recorded"), err.constData());  // it really died before closing

    const Sums s = read_back(rec.toStdString());
    QVERIFY2(s.error.empty(), s.error.c_str());
    QCOMPARE(s.frames.size(), std::size_t(1));
    // Exact: every injected report was on disk before the kill.
    QCOMPARE(s.frames[0], 200LL);
    QCOMPARE(s.x[0], m[0].sum_x);
    QCOMPARE(s.y[0], m[0].sum_y);

    // The kill landing mid-write: cut the file inside its last frame (after
    // that frame's first event line, before its SYN_REPORT).
    const std::string text = read_file(rec);
    const std::size_t inside = inside_last_frame(text);
    QVERIFY(inside != std::string::npos);
    for (const std::size_t cut : {inside, inside + 8}) {
      const QString cut_path = bed.path(QStringLiteral("cut-%1.yaml").arg(cut));
      Bed::write_file(cut_path, text.substr(0, cut));
      Warnings warnings;
      const Sums c = read_back(cut_path.toStdString());
      QVERIFY2(c.error.empty(), c.error.c_str());
      QCOMPARE(c.frames[0], 199LL);  // up to the last complete frame
      QCOMPARE(c.x[0], m[0].sum_x - m[0].last_dx);
      QCOMPARE(c.y[0], m[0].sum_y - m[0].last_dy);
      QVERIFY2(warnings.text().find(cut_path.toStdString() + ":") != std::string::npos &&
                   warnings.text().find("ends in the middle of a frame") != std::string::npos,
               warnings.text().c_str());
    }
  }

  void sigkill_three_mice_reads_back_from_the_spools() {
    // Devices 1 and 2 live in REC.dev1.part / REC.dev2.part until close(),
    // which SIGKILL prevents: opening REC alone must find them, say so, and
    // read back every mouse exactly — in the library and through the CLI.
    const std::vector<Injected> m{motion(150, 1), motion(180, 5), motion(120, 7)};
    const Bed bed({mouse(10), mouse(11), mouse(12)}, m);
    const QString rec = bed.path(QStringLiteral("three.yaml"));
    QByteArray err;
    const int code = record_and_kill(bed, rec, m[0].frames + m[1].frames + m[2].frames, &err);
    QVERIFY2(code == 128 + 9, qPrintable(QString::number(code) + QLatin1Char(' ') + QString::fromUtf8(err)));
    QVERIFY(QFile::exists(rec + QStringLiteral(".dev1.part")) && QFile::exists(rec + QStringLiteral(".dev2.part")));

    {
      Warnings warnings;
      const Sums s = read_back(rec.toStdString());
      QVERIFY2(s.error.empty(), s.error.c_str());
      QCOMPARE(s.frames.size(), std::size_t(3));
      for (int i = 0; i < 3; ++i) {
        QCOMPARE(s.frames[i], static_cast<long long>(m[i].frames));
        QCOMPARE(s.x[i], m[i].sum_x);
        QCOMPARE(s.y[i], m[i].sum_y);
      }
      QVERIFY2(warnings.text().find(rec.toStdString() + ": interrupted recording") != std::string::npos &&
                   warnings.text().find("three.yaml.dev1.part..three.yaml.dev2.part") != std::string::npos,
               warnings.text().c_str());
    }

    // `odomice info` opens it the same way: exit 0, the ports and frames.
    const Run info = run_odomice({QStringLiteral("info"), QStringLiteral("--json"), rec});
    QVERIFY2(info.exit_code == 0, info.err.constData());
    QVERIFY2(info.err.contains("interrupted recording"), info.err.constData());
    const QJsonArray devices = QJsonDocument::fromJson(info.out).object().value(QStringLiteral("devices")).toArray();
    QCOMPARE(devices.size(), 3);
    for (int i = 0; i < 3; ++i) {
      const QJsonObject d = devices[i].toObject();
      QCOMPARE(d.value(QStringLiteral("port")).toString(), QStringLiteral("usb-0000:00:14.0-%1").arg(i + 1));
      QCOMPARE(d.value(QStringLiteral("frames")).toInteger(), static_cast<qint64>(m[i].frames));
    }

    // Concatenating the parts (what close() would have done) is the same recording.
    const QString joined = bed.path(QStringLiteral("joined.yaml"));
    Bed::write_file(joined, read_file(rec) + read_file(rec + QStringLiteral(".dev1.part")) +
                                read_file(rec + QStringLiteral(".dev2.part")));
    const Sums j = read_back(joined.toStdString());
    QVERIFY2(j.error.empty(), j.error.c_str());
    QCOMPARE(j.frames, read_back(rec.toStdString()).frames);

    // A spool cut inside its last frame loses exactly that frame, with a
    // warning naming the spool.
    const QString spool2 = rec + QStringLiteral(".dev2.part");
    const std::string text2 = read_file(spool2);
    const std::size_t inside = inside_last_frame(text2);
    QVERIFY(inside != std::string::npos);
    Bed::write_file(spool2, text2.substr(0, inside));
    {
      Warnings warnings;
      const Sums c = read_back(rec.toStdString());
      QVERIFY2(c.error.empty(), c.error.c_str());
      QCOMPARE(c.frames[0], static_cast<long long>(m[0].frames));
      QCOMPARE(c.frames[1], static_cast<long long>(m[1].frames));
      QCOMPARE(c.frames[2], static_cast<long long>(m[2].frames - 1));
      QCOMPARE(c.x[2], m[2].sum_x - m[2].last_dx);
      QVERIFY2(warnings.text().find(spool2.toStdString() + ":") != std::string::npos &&
                   warnings.text().find("ends in the middle of a frame of device 2") != std::string::npos,
               warnings.text().c_str());
    }

    // A spool gone: a clear error naming it, not a recording without that mouse.
    QVERIFY(QFile::remove(rec + QStringLiteral(".dev1.part")));
    const Sums gone = read_back(rec.toStdString());
    QVERIFY2(gone.error.find("ndevices is 3 but the file lists 1 device(s) and the spool " + rec.toStdString() +
                             ".dev1.part of an interrupted recording is missing") != std::string::npos,
             gone.error.c_str());
  }
};

QTEST_GUILESS_MAIN(TestFaultsRecord)
#include "tst_faults_record.moc"
