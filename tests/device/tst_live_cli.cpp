// End-to-end tests of `odomice devices` and `odomice record` against fake
// mice: the test writes umockdev files (device description, ioctl dumps,
// evemu events) and runs `umockdev-run ... -- odomice ...`.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>

#include "fake_mouse.hpp"

using namespace odomice::test;

namespace {

struct Run {
  int exit_code = -1;
  QByteArray out, err;
};

void write_file(const QString& path, const std::string& text) {
  std::ofstream f(path.toStdString());
  f << text;
}

// Motion of one fake mouse: `n` <= 400 reports 2 ms apart, with known sums.
// The stamps stay within 5.100000..5.898000 s: umockdev 0.17 parses the
// microseconds of an evemu line with a leading zero as octal ("5.004000"
// becomes 5.002048), which a kernel device never does.
struct Injected {
  std::string events;
  long long sum_x = 0, sum_y = 0;
  int frames = 0;
};

Injected motion(int n, int seed) {
  Injected m;
  for (int k = 0; k < n; ++k) {
    const int dx = (k * 7 + seed) % 23 - 11, dy = (k * 5 + 3 * seed) % 19 - 9;
    const int x = (dx == 0 && dy == 0) ? 1 : dx;
    m.events += evemu_motion(5'100'000 + k * 2000, x, dy);
    m.sum_x += x;
    m.sum_y += dy;
    ++m.frames;
  }
  return m;
}

class Bed {
 public:
  explicit Bed(const std::vector<FakeDevice>& devices, const std::vector<Injected>& motion = {}) {
    std::string description;
    for (std::size_t i = 0; i < devices.size(); ++i) {
      const auto& d = devices[i];
      description += umockdev_description(d) + "\n";
      const QString n = QString::number(d.event_number);
      write_file(dir_.filePath(QStringLiteral("event") + n + QStringLiteral(".ioctl")), ioctl_dump(d));
      args_ << QStringLiteral("-i")
            << QString::fromStdString(d.node()) + QStringLiteral("=") + dir_.filePath(QStringLiteral("event") + n + QStringLiteral(".ioctl"));
      if (i < motion.size()) {
        write_file(dir_.filePath(QStringLiteral("event") + n + QStringLiteral(".events")), motion[i].events);
        args_ << QStringLiteral("-e")
              << QString::fromStdString(d.node()) + QStringLiteral("=") + dir_.filePath(QStringLiteral("event") + n + QStringLiteral(".events"));
      }
    }
    write_file(dir_.filePath(QStringLiteral("mice.umockdev")), description);
  }

  // odomice ARGS under umockdev-run (or a shell command line with `sh_cmd`).
  Run run(const QStringList& odomice_args, int timeout_ms = 20000) const {
    QStringList args{QStringLiteral("-d"), dir_.filePath(QStringLiteral("mice.umockdev"))};
    args << args_ << QStringLiteral("--") << QStringLiteral(ODOMICE_CLI) << odomice_args;
    return exec(args, timeout_ms);
  }
  Run run_shell(const QString& script, int timeout_ms = 20000) const {
    QStringList args{QStringLiteral("-d"), dir_.filePath(QStringLiteral("mice.umockdev"))};
    args << args_ << QStringLiteral("--") << QStringLiteral("sh") << QStringLiteral("-c") << script;
    return exec(args, timeout_ms);
  }
  QString path(const QString& name) const { return dir_.filePath(name); }

 private:
  static Run exec(const QStringList& args, int timeout_ms) {
    QProcess p;
    p.start(QStringLiteral(UMOCKDEV_RUN), args);
    Run r;
    if (!p.waitForFinished(timeout_ms)) {
      p.kill();
      p.waitForFinished();
      r.err = "timed out";
      return r;
    }
    r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
  }

  QTemporaryDir dir_;
  QStringList args_;
};

FakeDevice fake(int n, const std::string& name, const std::string& phys) {
  FakeDevice d;
  d.event_number = n;
  d.input_number = n + 20;
  d.name = name;
  d.phys = phys;
  return d;
}

Run run_odomice(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(ODOMICE_CLI), args);
  p.waitForFinished(20000);
  return Run{p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

}  // namespace

class TestLiveCli : public QObject {
  Q_OBJECT
 private slots:
  void devices_json() {
    FakeDevice kbd = fake(6, "Keyboard", "usb-0000:00:14.0-9/input0");
    kbd.kind = FakeKind::keyboard;
    FakeDevice b = fake(8, "Genius Laser Mouse", "usb-0000:00:14.0-2/input0");
    b.vendor = 0x0458;
    b.product = 0x003a;
    const Bed bed({fake(5, "Logitech USB Optical Mouse", "usb-0000:00:14.0-1.4/input0"), kbd, b});
    const Run r = bed.run({QStringLiteral("devices"), QStringLiteral("--json")});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const auto doc = QJsonDocument::fromJson(r.out);
    const QJsonArray devices = doc.object().value(QStringLiteral("devices")).toArray();
    QCOMPARE(devices.size(), 2);
    const QJsonObject first = devices[0].toObject();
    QCOMPARE(first.value(QStringLiteral("node")).toString(), QStringLiteral("/dev/input/event5"));
    QCOMPARE(first.value(QStringLiteral("name")).toString(), QStringLiteral("Logitech USB Optical Mouse"));
    QCOMPARE(first.value(QStringLiteral("port")).toString(), QStringLiteral("usb-0000:00:14.0-1.4"));
    QCOMPARE(first.value(QStringLiteral("vendor")).toString(), QStringLiteral("046d"));
    QCOMPARE(first.value(QStringLiteral("product")).toString(), QStringLiteral("c077"));
    const QJsonObject second = devices[1].toObject();
    QCOMPARE(second.value(QStringLiteral("node")).toString(), QStringLiteral("/dev/input/event8"));
    QCOMPARE(second.value(QStringLiteral("port")).toString(), QStringLiteral("usb-0000:00:14.0-2"));
    QCOMPARE(second.value(QStringLiteral("vendor")).toString(), QStringLiteral("0458"));
  }

  void devices_text_lists_one_line_per_mouse() {
    const Bed bed({fake(5, "Mouse A", "usb-0000:00:14.0-1/input0"), fake(7, "Mouse B", "usb-0000:00:14.0-3/input0")});
    const Run r = bed.run({QStringLiteral("devices")});
    QCOMPARE(r.exit_code, 0);
    const auto lines = r.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 2);
    QVERIFY(lines[0].startsWith("/dev/input/event5"));
    QVERIFY(lines[0].contains("usb-0000:00:14.0-1 "));
    QVERIFY(lines[1].contains("Mouse B"));
  }

  void record_then_info_gives_the_injected_sums() {
    // Two mice, 300 reports each (0.6 s in real time as umockdev replays it).
    const std::vector<Injected> motion{::motion(300, 1), ::motion(300, 4)};
    const Bed bed({fake(10, "Mouse A", "usb-0000:00:14.0-1/input0"), fake(11, "Mouse B", "usb-0000:00:14.0-2/input0")},
                  motion);
    const QString rec = bed.path(QStringLiteral("run.yaml"));
    const Run r = bed.run({QStringLiteral("record"), QStringLiteral("-o"), rec, QStringLiteral("--duration"),
                           QStringLiteral("1.5"), QStringLiteral("--grab")});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    QVERIFY2(r.err.contains("recorded 600 frames"), r.err.constData());

    const Run info = run_odomice({QStringLiteral("info"), QStringLiteral("--json"), rec});
    QVERIFY2(info.exit_code == 0, info.err.constData());
    const QJsonArray devices = QJsonDocument::fromJson(info.out).object().value(QStringLiteral("devices")).toArray();
    QCOMPARE(devices.size(), 2);
    for (int i = 0; i < 2; ++i) {
      const QJsonObject d = devices[i].toObject();
      // Exact: integer counts written and read back.
      QCOMPARE(d.value(QStringLiteral("frames")).toInteger(), qint64(motion[i].frames));
      QCOMPARE(d.value(QStringLiteral("sum_rel_x")).toInteger(), qint64(motion[i].sum_x));
      QCOMPARE(d.value(QStringLiteral("sum_rel_y")).toInteger(), qint64(motion[i].sum_y));
      QCOMPARE(d.value(QStringLiteral("dropped")).toInteger(), qint64(0));
      QCOMPARE(d.value(QStringLiteral("port")).toString(),
               QStringLiteral("usb-0000:00:14.0-%1").arg(i + 1));
      // The injected stamps are 2 ms apart: 299 gaps.
      QVERIFY2(std::abs(d.value(QStringLiteral("duration_s")).toDouble() - 0.598) < 1e-9,
               qPrintable(QString::number(d.value(QStringLiteral("duration_s")).toDouble())));
    }
  }

  void sigterm_closes_the_recording_cleanly() {
    const std::vector<Injected> motion{::motion(200, 2)};
    const Bed bed({fake(10, "Mouse A", "usb-0000:00:14.0-1/input0")}, motion);
    const QString rec = bed.path(QStringLiteral("term.yaml"));
    // No --duration: only the signal ends it (after the 0.4 s of motion).
    const QString script = QStringLiteral("'%1' record -o '%2' & pid=$!; sleep 1.2; kill -TERM $pid; wait $pid")
                               .arg(QStringLiteral(ODOMICE_CLI), rec);
    const Run r = bed.run_shell(script);
    QVERIFY2(r.exit_code == 0, r.err.constData());
    QVERIFY2(r.err.contains("recorded 200 frames"), r.err.constData());
    const Run info = run_odomice({QStringLiteral("info"), QStringLiteral("--json"), rec});
    QVERIFY2(info.exit_code == 0, info.err.constData());
    const QJsonObject d =
        QJsonDocument::fromJson(info.out).object().value(QStringLiteral("devices")).toArray()[0].toObject();
    QCOMPARE(d.value(QStringLiteral("sum_rel_x")).toInteger(), qint64(motion[0].sum_x));
    QCOMPARE(d.value(QStringLiteral("sum_rel_y")).toInteger(), qint64(motion[0].sum_y));
  }

  void live_track_streams_rows_to_the_expected_end() {
    // Three mice, nose forward (θ = 0), 10000 counts/m: each report is
    // REL_Y −20 = 2 mm forward, 150 reports 8 ms apart (125 Hz, 0.25 m/s) →
    // a 0.3 m straight push. Checks the wiring of live tracking: rows come
    // out flushed, one per step, and end where the push ended. Frame-exact
    // delivery is tst_live_source's job; here umockdev replays each mouse's
    // file on its own thread, and under load their relative timing is off by
    // a few ms, which no kernel does: at 0.25 m/s that is ~1 mm of apparent
    // disagreement between mice, so 3 mm / 0.02 rad are the bounds (a lost
    // frame is 2 mm per mouse, a mirrored axis 0.6 m, a lost mouse fails
    // the match). Each file starts with a bare SYN_REPORT 1 s before the
    // motion, so the timelines do not depend on when each node was opened.
    std::vector<Injected> motion(3);
    for (auto& m : motion) {
      m.events = "E: 4.100000 0000 0000 0\n";
      for (int k = 0; k < 150; ++k) {
        m.events += evemu_motion(5'100'000 + k * 8000, 0, -20);
        m.sum_y -= 20;
        ++m.frames;
      }
    }
    const Bed bed({fake(10, "Mouse A", "usb-0000:00:14.0-1/input0"), fake(11, "Mouse B", "usb-0000:00:14.0-2/input0"),
                   fake(12, "Mouse C", "usb-0000:00:14.0-3/input0")},
                  motion);
    const QString cal = bed.path(QStringLiteral("cal.json"));
    write_file(cal, R"({"format":"odomice-calibration","version":1,"surface":"test","mice":[
      {"device":{"port":"usb-0000:00:14.0-1"},"theta_rad":0,"position_m":[0.1,0.1],"counts_per_m":[10000,10000]},
      {"device":{"port":"usb-0000:00:14.0-2"},"theta_rad":0,"position_m":[0.1,-0.1],"counts_per_m":[10000,10000]},
      {"device":{"port":"usb-0000:00:14.0-3"},"theta_rad":0,"position_m":[-0.1,0.0],"counts_per_m":[10000,10000]}]})");
    const QString script = QStringLiteral("'%1' track --params '%2' & pid=$!; sleep 3; kill -TERM $pid; wait $pid")
                               .arg(QStringLiteral(ODOMICE_CLI), cal);
    const Run r = bed.run_shell(script);
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const auto lines = r.out.trimmed().split('\n');
    QVERIFY2(lines.size() > 100, r.out.constData());  // ~120 steps of 10 ms
    QVERIFY(lines[0].startsWith("t_s,x_m,y_m,phi_rad"));
    const auto last = lines.back().split(',');
    const double x = last[1].toDouble(), y = last[2].toDouble(), phi = last[3].toDouble();
    QVERIFY2(std::abs(x - 0.3) < 3e-3 && std::abs(y) < 3e-3 && std::abs(phi) < 0.02,
             lines.back().constData());
  }

  void record_unknown_node_is_a_clear_error() {
    const Bed bed({fake(10, "Mouse A", "usb-0000:00:14.0-1/input0")});
    const Run r = bed.run({QStringLiteral("record"), QStringLiteral("-o"), bed.path(QStringLiteral("x.yaml")),
                           QStringLiteral("/dev/input/event77")});
    QVERIFY(r.exit_code != 0);
    QVERIFY2(r.err.startsWith("odomice: /dev/input/event77: "), r.err.constData());
    QCOMPARE(r.err.count('\n'), 1);
  }
};

QTEST_GUILESS_MAIN(TestLiveCli)
#include "tst_live_cli.moc"
