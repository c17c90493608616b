// SPDX-License-Identifier: MIT
// End-to-end tests of `odomice devices` and `odomice record` against fake
// mice: the test writes umockdev files (device description, ioctl dumps,
// evemu events) and runs `umockdev-run ... -- odomice ...`.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "fake_mouse.hpp"
#include "offline_replay.hpp"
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
    // out flushed, one per step, and are the estimator's on exactly what
    // live track read. Its input (ODOMICE_LIVE_TRACE, app/cli/live_trace.hpp:
    // the frames in the order read, and the wall-clock advances) holds the
    // injected frames with their files' stamps, exactly; redone offline it
    // gives every row to the CSV's 9 digits; in stamp order the frames end
    // on the push to 1e-9. umockdev's per-mouse replay threads fall behind
    // one another under load (frames tens of ms late, which no kernel does),
    // so the live end is only held to offline_replay.hpp's loose bound. The
    // lead-in SYN_REPORT is 1 s before the motion.
    const Bed bed(push_mice(), push_motion(4'100'000));
    const QString cal = bed.push_calibration();
    const QString trace = bed.path(QStringLiteral("live.trace"));
    const Run r = bed.run_track(cal, 3, trace);
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const auto lines = r.out.trimmed().split('\n');
    QVERIFY2(lines.size() > 100, r.out.constData());  // ~120 steps of 10 ms
    QVERIFY(lines[0].startsWith("t_s,x_m,y_m,phi_rad"));

    const TraceReplay replay = replay_trace(cal, trace);
    QVERIFY2(replay.error.empty(), replay.error.c_str());
    QVERIFY(replay.finished);
    // The input is the injected push: per mouse 150 reports of (0, −20)
    // stamped as umockdev reads the file's 5.1 s + k·8 ms. It parses the
    // microseconds with strtol(base 0): the 12 reports in 6.000–6.099 s
    // ("6.004000") are read as octal, cut at an 8 or 9 ("6.028000" →
    // 6.000002), 4 of them back in time by up to 31.7 ms — the same for all
    // three mice, so no disagreement between them, but out of order within
    // each (the reader sorts each poll round). Compared as sorted sets.
    QCOMPARE(replay.devices.size(), std::size_t{3});
    std::vector<std::int64_t> expected;
    for (int k = 0; k < 150; ++k) {
      const std::int64_t us = 5'100'000 + k * 8000;
      const std::string usec = QStringLiteral("%1").arg(us % 1'000'000, 6, 10, QLatin1Char('0')).toStdString();
      expected.push_back(us / 1'000'000 * 1'000'000 + std::strtol(usec.c_str(), nullptr, 0));
    }
    std::sort(expected.begin(), expected.end());
    std::vector<std::vector<std::int64_t>> stamps(3);
    for (const odomice::Frame& f : replay.frames) {
      QVERIFY(f.device < 3 && f.kind == odomice::FrameKind::motion);
      QVERIFY2(f.dx == 0 && f.dy == -20, qPrintable(QStringLiteral("%1 %2").arg(f.dx).arg(f.dy)));
      stamps[f.device].push_back(f.t_us);
    }
    for (auto& d : stamps) {
      std::sort(d.begin(), d.end());
      QCOMPARE(d, expected);
    }

    // Every row is the offline step (t_s printed %.6f, the pose %.9g).
    QCOMPARE(std::size_t(lines.size() - 1), replay.steps.size());
    for (std::size_t i = 0; i < replay.steps.size(); ++i) {
      const auto row = lines[qsizetype(i) + 1].split(',');
      const ReplayedStep& st = replay.steps[i];
      const odomice::Pose2 live{row[1].toDouble(), row[2].toDouble(), row[3].toDouble()};
      QVERIFY2(std::abs(row[0].toDouble() - st.t_s) < 1e-6 && pose_distance(live, st.pose) < 1e-8,
               qPrintable(QStringLiteral("row %1: %2; offline %3 %4 %5 %6")
                              .arg(i + 1).arg(QString::fromUtf8(lines[qsizetype(i) + 1]))
                              .arg(st.t_s, 0, 'f', 6).arg(st.pose.x_m).arg(st.pose.y_m).arg(st.pose.phi_rad)));
    }
    const auto ideal = replay_frames(cal, replay.devices, sorted_by_stamp(replay.frames));
    QVERIFY(!ideal.empty());
    const odomice::Pose2 id = ideal.back().pose;
    const odomice::Pose2 end = replay.steps.back().pose;
    qInfo("live end x %.6f y %.6f phi %.6f, frames up to %.1f ms late; the same frames in stamp order: %.9f %.9f %.9f",
          end.x_m, end.y_m, end.phi_rad, max_lateness_us(replay.frames) * 1e-3, id.x_m, id.y_m, id.phi_rad);
    QVERIFY2(pose_distance(id, odomice::Pose2{kPushLengthM, 0.0, 0.0}) < 1e-9,
             qPrintable(QStringLiteral("stamp order: end %1 %2 %3").arg(id.x_m).arg(id.y_m).arg(id.phi_rad)));
    QVERIFY2(std::abs(end.x_m - kPushLengthM) < kLivePushBoundM && std::abs(end.y_m) < kLivePushBoundM &&
                 std::abs(end.phi_rad) < kLivePushBoundRad,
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
