// `odomice record` killed with SIGKILL mid-run (a laptop running flat is
// worse, but SIGKILL is the harshest a test can do): nothing that the
// recorder flushed may be lost, and the file must read back up to its last
// complete frame. Fake mice under umockdev-run, as tst_live_cli does.
//
// The recorder flushes at least every 500 ms (cmd_record.cpp): the test
// kills it once the file holds as many frames as were injected (0.4 s of
// motion), and the file must then read back every one, exactly — SIGKILL
// leaves no chance to close or append anything. A kill can also land
// while stdio writes a full buffer mid-line; that cut is reproduced by
// truncating the killed file inside its last frame: the reader must then
// drop exactly that frame, with a warning naming the file.
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <mutex>
#include <sstream>

#include "fake_mouse.hpp"
#include "odomice/log.hpp"
#include "odomice/recording.hpp"

using namespace odomice;
using namespace odomice::test;

namespace {

void write_file(const QString& path, const std::string& text) {
  std::ofstream f(path.toStdString(), std::ios::binary);
  f << text;
}

std::string read_file(const QString& path) {
  std::ifstream f(path.toStdString(), std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Injected {
  std::string events;
  long long sum_x = 0, sum_y = 0;
  int frames = 0;
  long long last_dx = 0, last_dy = 0;
};

// `n` <= 200 reports 2 ms apart from 5.1 s (microseconds >= 100000: see
// fake_mouse.hpp on umockdev's octal reading), known sums.
Injected motion(int n, int seed) {
  Injected m;
  for (int k = 0; k < n; ++k) {
    const int dx = (k * 7 + seed) % 23 - 11, dy = (k * 5 + 3 * seed) % 19 - 9;
    const int x = (dx == 0 && dy == 0) ? 1 : dx;
    m.events += evemu_motion(5'100'000 + k * 2000, x, dy);
    m.sum_x += x;
    m.sum_y += dy;
    m.last_dx = x;
    m.last_dy = dy;
    ++m.frames;
  }
  return m;
}

FakeDevice fake(int n, const std::string& phys) {
  FakeDevice d;
  d.event_number = n;
  d.input_number = n + 20;
  d.name = "Mouse " + std::to_string(n);
  d.phys = phys;
  return d;
}

struct Sums {
  std::vector<long long> frames, x, y;
  std::string error;
};

Sums read_back(const std::string& path) {
  Sums s;
  auto src = open_recording(path);
  if (!src) {
    s.error = src.error().message;
    return s;
  }
  const std::size_t n = (*src)->devices().size();
  s.frames.assign(n, 0);
  s.x.assign(n, 0);
  s.y.assign(n, 0);
  std::vector<Frame> buf(256);
  for (;;) {
    auto got = (*src)->read(buf);
    if (!got) {
      s.error = got.error().message;
      return s;
    }
    if (*got == 0) return s;
    for (std::size_t i = 0; i < *got; ++i) {
      if (buf[i].kind != FrameKind::motion) continue;
      ++s.frames[buf[i].device];
      s.x[buf[i].device] += buf[i].dx;
      s.y[buf[i].device] += buf[i].dy;
    }
  }
}

class Bed {
 public:
  Bed(const std::vector<FakeDevice>& devices, const std::vector<Injected>& motion) {
    std::string description;
    for (std::size_t i = 0; i < devices.size(); ++i) {
      const auto& d = devices[i];
      description += umockdev_description(d) + "\n";
      const QString n = QString::number(d.event_number);
      const QString ioctl = dir_.filePath(QStringLiteral("event") + n + QStringLiteral(".ioctl"));
      const QString events = dir_.filePath(QStringLiteral("event") + n + QStringLiteral(".events"));
      write_file(ioctl, ioctl_dump(d));
      write_file(events, motion[i].events);
      args_ << QStringLiteral("-i") << QString::fromStdString(d.node()) + QLatin1Char('=') + ioctl
            << QStringLiteral("-e") << QString::fromStdString(d.node()) + QLatin1Char('=') + events;
    }
    write_file(dir_.filePath(QStringLiteral("mice.umockdev")), description);
  }

  // Starts `odomice record -o REC`, waits until the file and its spools hold
  // `frames` SYN_REPORTs (flushed, so on disk — a fixed sleep was flaky on a
  // loaded machine), then SIGKILLs it; returns the shell's exit code (that of
  // `wait`: 128 + 9 when the kill landed). Gives up waiting after 20 s.
  int record_and_kill(const QString& rec, int frames, QByteArray* err) const {
    const QString script =
        QStringLiteral("'%1' record -o '%2' & pid=$!; i=0; "
                       "while [ $(cat '%2' '%2'.dev*.part 2>/dev/null | grep -c SYN_REPORT) -lt %3 ] && [ $i -lt 200 ]; "
                       "do sleep 0.1; i=$((i+1)); done; kill -KILL $pid; wait $pid")
            .arg(QStringLiteral(ODOMICE_CLI), rec, QString::number(frames));
    QStringList args{QStringLiteral("-d"), dir_.filePath(QStringLiteral("mice.umockdev"))};
    args << args_ << QStringLiteral("--") << QStringLiteral("sh") << QStringLiteral("-c") << script;
    QProcess p;
    p.start(QStringLiteral(UMOCKDEV_RUN), args);
    if (!p.waitForFinished(30000)) {
      p.kill();
      p.waitForFinished();
      return -1;
    }
    *err = p.readAllStandardError();
    return p.exitCode();
  }
  QString path(const QString& name) const { return dir_.filePath(name); }

 private:
  QTemporaryDir dir_;
  QStringList args_;
};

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

}  // namespace

class TestFaultsRecord : public QObject {
  Q_OBJECT
 private slots:
  void sigkill_one_mouse_loses_nothing_flushed() {
    const std::vector<Injected> m{motion(200, 3)};
    const Bed bed({fake(10, "usb-0000:00:14.0-1/input0")}, m);
    const QString rec = bed.path(QStringLiteral("killed.yaml"));
    QByteArray err;
    const int code = bed.record_and_kill(rec, m[0].frames, &err);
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
    const auto last_entry = text.rfind("- evdev:");
    QVERIFY(last_entry != std::string::npos);
    const auto first_event_end = text.find('\n', text.find("- [", last_entry));
    QVERIFY(first_event_end != std::string::npos);
    for (const std::size_t cut : {first_event_end + 1, first_event_end + 9}) {
      const QString cut_path = bed.path(QStringLiteral("cut-%1.yaml").arg(cut));
      write_file(cut_path, text.substr(0, cut));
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

  void sigkill_two_mice_keeps_both_in_file_and_spool() {
    // Device 1 lives in the spool REC.dev1.part until close(), which SIGKILL
    // prevents: the main file alone says where the rest is, and
    // `cat REC REC.dev1.part` (what the message says) reads back both mice
    // exactly.
    const std::vector<Injected> m{motion(150, 1), motion(180, 5)};
    const Bed bed({fake(10, "usb-0000:00:14.0-1/input0"), fake(11, "usb-0000:00:14.0-2/input0")}, m);
    const QString rec = bed.path(QStringLiteral("two.yaml"));
    QByteArray err;
    const int code = bed.record_and_kill(rec, m[0].frames + m[1].frames, &err);
    QVERIFY2(code == 128 + 9, qPrintable(QString::number(code) + QLatin1Char(' ') + QString::fromUtf8(err)));

    const Sums alone = read_back(rec.toStdString());
    QVERIFY2(alone.error.find("ndevices is 2 but the file lists 1 device(s)") != std::string::npos &&
                 alone.error.find("append " + rec.toStdString() + ".devN.part") != std::string::npos,
             alone.error.c_str());

    const QString joined = bed.path(QStringLiteral("joined.yaml"));
    write_file(joined, read_file(rec) + read_file(rec + QStringLiteral(".dev1.part")));
    const Sums s = read_back(joined.toStdString());
    QVERIFY2(s.error.empty(), s.error.c_str());
    QCOMPARE(s.frames.size(), std::size_t(2));
    for (int i = 0; i < 2; ++i) {
      QCOMPARE(s.frames[i], static_cast<long long>(m[i].frames));
      QCOMPARE(s.x[i], m[i].sum_x);
      QCOMPARE(s.y[i], m[i].sum_y);
    }
  }
};

QTEST_GUILESS_MAIN(TestFaultsRecord)
#include "tst_faults_record.moc"
