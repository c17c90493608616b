// End-to-end tests of `odomice devices` and `odomice record` against fake
// mice: the test writes umockdev files (device description, ioctl dumps,
// evemu events) and runs `umockdev-run ... -- odomice ...`.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>

#include "fake_mouse.hpp"
#include "umockdev_bed.hpp"

using namespace odomice::test;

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
    // Two mice, 300 reports each (0.6 s in real time as umockdev replays it,
    // after motion()'s 1 s lead-in).
    const std::vector<Injected> motion{odomice::test::motion(300, 1), odomice::test::motion(300, 4)};
    const Bed bed({fake(10, "Mouse A", "usb-0000:00:14.0-1/input0"), fake(11, "Mouse B", "usb-0000:00:14.0-2/input0")},
                  motion);
    const QString rec = bed.path(QStringLiteral("run.yaml"));
    const Run r = bed.run({QStringLiteral("record"), QStringLiteral("-o"), rec, QStringLiteral("--duration"),
                           QStringLiteral("2.5"), QStringLiteral("--grab")});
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
    const std::vector<Injected> motion{odomice::test::motion(200, 2)};
    const Bed bed({fake(10, "Mouse A", "usb-0000:00:14.0-1/input0")}, motion);
    const QString rec = bed.path(QStringLiteral("term.yaml"));
    // No --duration: only the signal ends it (after the 1 s lead-in and the
    // 0.4 s of motion).
    const QString script = QStringLiteral("'%1' record -o '%2' & pid=$!; sleep 2.5; kill -TERM $pid; wait $pid")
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
    // umockdev_bed.hpp's push: three mice, nose forward, each report REL_Y
    // −20 = 2 mm forward, 150 reports 8 ms apart (125 Hz, 0.25 m/s) → a
    // 0.3 m straight push. Checks the wiring of live tracking: rows come
    // out flushed, one per step, and end where the push ended. Frame-exact
    // delivery is tst_live_source's job; here umockdev replays each mouse's
    // file on its own thread, and under load their relative timing is off by
    // a few ms, which no kernel does: at 0.25 m/s that is ~1 mm of apparent
    // disagreement between mice, so 3 mm / 0.02 rad are the bounds (a lost
    // frame is 2 mm per mouse, a mirrored axis 0.6 m, a lost mouse fails
    // the match). The lead-in SYN_REPORT is 1 s before the motion.
    const Bed bed(push_mice(), push_motion(4'100'000));
    const Run r = bed.run_track(bed.push_calibration(), 3);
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
