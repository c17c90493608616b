// `odomice serve` on live (fake, umockdev) mice, watched by the independent
// Node.js Foxglove client: the raw frames arrive complete (what lets a
// remote odomice-gui run its own estimator) and the served pose ends where
// the push ended. Label device (umockdev replays in real time).
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTest>

#include <cmath>

#include "fake_mouse.hpp"
#include "umockdev_bed.hpp"

using namespace odomice::test;

class TestRemoteLive : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    if (QStandardPaths::findExecutable(QStringLiteral("node")).isEmpty() ||
        !QFile::exists(QStringLiteral(ODOMICE_REMOTE_NODE_DIR "/node_modules/@foxglove/ws-protocol/package.json")))
      QSKIP("node / tests/remote/node/node_modules missing: run scripts/install-deps.sh");
  }

  // Three mice, nose forward, 10000 counts/m, each reporting REL_Y −20
  // (2 mm forward) 150 times 8 ms apart: a 0.3 m push that starts 2.5 s
  // after the mice are opened, so the client has subscribed by then. Frame
  // counts and sums are integers passed through: exact. The pose bounds are
  // tst_live_cli's live-track ones (3 mm, 0.02 rad: umockdev's per-mouse
  // replay threads drift a few ms apart under load, ~1 mm at 0.25 m/s).
  void live_mice_are_served() {
    std::vector<Injected> motion(3);
    for (auto& m : motion) {
      m.events = "E: 2.600000 0000 0000 0\n";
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
    Bed::write_file(cal, R"({"format":"odomice-calibration","version":1,"surface":"test","mice":[
      {"device":{"port":"usb-0000:00:14.0-1"},"theta_rad":0,"position_m":[0.1,0.1],"counts_per_m":[10000,10000]},
      {"device":{"port":"usb-0000:00:14.0-2"},"theta_rad":0,"position_m":[0.1,-0.1],"counts_per_m":[10000,10000]},
      {"device":{"port":"usb-0000:00:14.0-3"},"theta_rad":0,"position_m":[-0.1,0.0],"counts_per_m":[10000,10000]}]})");
    const QString out = bed.path(QStringLiteral("serve.out"));
    const QString summary = bed.path(QStringLiteral("client.json"));
    // serve in the background; the client once the port is printed; it
    // collects for 5 s (past the push's end at ~3.7 s), then SIGTERM.
    const QString script =
        QStringLiteral("'%1' serve --params '%2' --listen 127.0.0.1:0 > '%3' & pid=$!; "
                       "n=0; until grep -q 'ws://' '%3' || [ $n -gt 200 ]; do sleep 0.05; n=$((n+1)); done; "
                       "port=$(sed -n 's/.*ws:\\/\\/127.0.0.1:\\([0-9]*\\) .*/\\1/p' '%3'); "
                       "node '%4/client.js' ws://127.0.0.1:$port --subscribe /odomice/pose,/odomice/frames,/odomice/health "
                       "--timeout-s 5 --out '%5'; kill -TERM $pid; wait $pid")
            .arg(QStringLiteral(ODOMICE_CLI), cal, out, QStringLiteral(ODOMICE_REMOTE_NODE_DIR), summary);
    const Run r = bed.run_shell(script, 30000);
    QVERIFY2(r.exit_code == 0, r.err.constData());
    QFile f(summary);
    QVERIFY2(f.open(QIODevice::ReadOnly), r.err.constData());
    const QJsonObject s = QJsonDocument::fromJson(f.readAll()).object();

    const QJsonObject frames = s.value(QStringLiteral("frames")).toObject();
    QCOMPARE(frames.size(), 3);
    for (int i = 1; i <= 3; ++i) {
      const QJsonObject d = frames.value(QStringLiteral("usb-0000:00:14.0-%1").arg(i)).toObject();
      QCOMPARE(d.value(QStringLiteral("motion")).toInt(), 150);
      QCOMPARE(d.value(QStringLiteral("sum_dx")).toInt(), 0);
      QCOMPARE(d.value(QStringLiteral("sum_dy")).toInt(), -3000);
    }
    const QJsonObject counts = s.value(QStringLiteral("counts")).toObject();
    QVERIFY(counts.value(QStringLiteral("/odomice/pose")).toInt() > 100);  // ~120 steps of 10 ms
    QVERIFY(counts.value(QStringLiteral("/odomice/health")).toInt() > 5);
    const QJsonObject pos = s.value(QStringLiteral("last")).toObject().value(QStringLiteral("/odomice/pose")).toObject()
                                .value(QStringLiteral("pose")).toObject();
    const double x = pos.value(QStringLiteral("position")).toObject().value(QStringLiteral("x")).toDouble();
    const double y = pos.value(QStringLiteral("position")).toObject().value(QStringLiteral("y")).toDouble();
    const QJsonObject q = pos.value(QStringLiteral("orientation")).toObject();
    const double phi = 2 * std::atan2(q.value(QStringLiteral("z")).toDouble(), q.value(QStringLiteral("w")).toDouble());
    QVERIFY2(std::abs(x - 0.3) < 3e-3 && std::abs(y) < 3e-3 && std::abs(phi) < 0.02,
             qPrintable(QStringLiteral("end %1 %2 %3").arg(x).arg(y).arg(phi)));
    QVERIFY2(r.err.contains("client 1 (") && r.err.contains(" 0 dropped"), r.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestRemoteLive)
#include "tst_remote_live.moc"
