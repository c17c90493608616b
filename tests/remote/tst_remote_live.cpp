// `odomice serve` on live (fake, umockdev) mice, watched by the independent
// Node.js Foxglove client: the raw frames arrive complete (what lets a
// remote odomice-gui run its own estimator) and the served pose ends where
// the push ended. Label device (umockdev replays in real time).
#include <QJsonArray>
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

  // umockdev_bed.hpp's push: three mice, nose forward, 10000 counts/m, each
  // reporting REL_Y −20 (2 mm forward) 150 times 8 ms apart: a 0.3 m push
  // that starts 2.5 s after the mice are opened (lead-in at 2.6 s), so the
  // client has subscribed by then. Frame counts and sums are integers
  // passed through: exact. The pose bounds are tst_live_cli's live-track
  // ones (3 mm, 0.02 rad: umockdev's per-mouse replay threads drift a few
  // ms apart under load, ~1 mm at 0.25 m/s).
  void live_mice_are_served() {
    const Bed bed(push_mice(), push_motion(2'600'000));
    const QString cal = bed.push_calibration();
    const QString out = bed.path(QStringLiteral("serve.out"));
    const QString summary = bed.path(QStringLiteral("client.json"));
    // serve in the background; the client once the port is printed. Once
    // the client has all 450 motion frames and 30 poses after them (serve
    // closes the steps of still mice 200 ms behind; a fixed 5 s wait was
    // overrun on a cold machine: x short by 3.5 mm, the last steps still
    // open), serve gets SIGTERM and closes the connection, which ends the
    // client. The 20 s client timeout only bounds a broken run.
    const QString done = bed.path(QStringLiteral("client.done"));
    const QString script =
        QStringLiteral("'%1' serve --params '%2' --listen 127.0.0.1:0 > '%3' & pid=$!; "
                       "n=0; until grep -q 'ws://' '%3' || [ $n -gt 200 ]; do sleep 0.05; n=$((n+1)); done; "
                       "port=$(sed -n 's/.*ws:\\/\\/127.0.0.1:\\([0-9]*\\) .*/\\1/p' '%3'); "
                       "node '%4/client.js' ws://127.0.0.1:$port --subscribe /odomice/pose,/odomice/frames,/odomice/health "
                       "--timeout-s 20 --done-after-motion 450 --done-file '%6' --out '%5' & client=$!; "
                       "n=0; until [ -f '%6' ] || [ $n -gt 400 ]; do sleep 0.05; n=$((n+1)); done; "
                       "kill -TERM $pid; wait $pid; rc=$?; wait $client; exit $rc")
            .arg(QStringLiteral(ODOMICE_CLI), cal, out, QStringLiteral(ODOMICE_REMOTE_NODE_DIR), summary, done);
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
    // The mice are still for 2.5 s after the client subscribed: the first
    // frames message is the idle device list (what lets a viewer that
    // connects to a standing robot start at once), frames empty.
    const QJsonObject first = s.value(QStringLiteral("first")).toObject()
                                  .value(QStringLiteral("/odomice/frames")).toObject();
    QCOMPARE(first.value(QStringLiteral("devices")).toArray().size(), 3);
    QCOMPARE(first.value(QStringLiteral("frames")).toArray().size(), 0);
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
