// SPDX-License-Identifier: MIT
// `odomice serve` on live (fake, umockdev) mice, watched by the independent
// Node.js Foxglove client: the raw frames arrive complete (what lets a
// remote odomice-gui run its own estimator), the served poses are the
// estimator's on exactly those frames, and the last of them — the steps
// estimator.finish() closes — reach the client before the close also when
// SIGTERM comes while they are still open. Label device (umockdev replays
// in real time).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTest>

#include <cmath>
#include <map>

#include "fake_mouse.hpp"
#include "offline_replay.hpp"
#include "umockdev_bed.hpp"

using namespace odomice::test;
using odomice::DeviceInfo;
using odomice::Frame;
using odomice::FrameKind;
using odomice::Pose2;

namespace {

// What the client saw (client.js --log).
struct Served {
  Run run;
  QJsonObject summary;
  std::vector<DeviceInfo> devices;
  std::vector<Frame> frames;             // in arrival order
  std::map<std::int64_t, Pose2> poses;   // by log time, µs
  Pose2 last_pose;                       // the last /odomice/pose received
};

FrameKind kind_of(const QString& name) {
  if (name == QStringLiteral("dropped")) return FrameKind::dropped;
  if (name == QStringLiteral("added")) return FrameKind::device_added;
  if (name == QStringLiteral("removed")) return FrameKind::device_removed;
  return FrameKind::motion;
}

Pose2 pose_of(double x, double y, double qz, double qw) { return {x, y, 2 * std::atan2(qz, qw)}; }

// umockdev_bed.hpp's push: three mice, nose forward, 10000 counts/m, each
// reporting REL_Y −20 (2 mm forward) 150 times 8 ms apart: a 0.3 m push
// that starts 2.5 s after the mice are opened (lead-in at 2.6 s), so the
// client has subscribed by then. serve runs in the background, the client
// once the port is printed; once the client has all 450 motion frames and
// `done_poses` poses after them, serve gets SIGTERM and closes the
// connection, which ends the client. The 20 s client timeout only bounds a
// broken run.
Served serve_push(const Bed& bed, const QString& cal, int done_poses) {
  const QString out = bed.path(QStringLiteral("serve.out"));
  const QString summary = bed.path(QStringLiteral("client.json"));
  const QString done = bed.path(QStringLiteral("client.done"));
  const QString script =
      QStringLiteral("'%1' serve --params '%2' --listen 127.0.0.1:0 > '%3' & pid=$!; "
                     "n=0; until grep -q 'ws://' '%3' || [ $n -gt 200 ]; do sleep 0.05; n=$((n+1)); done; "
                     "port=$(sed -n 's/.*ws:\\/\\/127.0.0.1:\\([0-9]*\\) .*/\\1/p' '%3'); "
                     "node '%4/client.js' ws://127.0.0.1:$port --subscribe /odomice/pose,/odomice/frames,/odomice/health "
                     "--timeout-s 20 --done-after-motion 450 --done-poses %7 --done-file '%6' --log --out '%5' & client=$!; "
                     "n=0; until [ -f '%6' ] || [ $n -gt 2000 ]; do sleep 0.01; n=$((n+1)); done; "
                     "kill -TERM $pid; wait $pid; rc=$?; wait $client; exit $rc")
          .arg(QStringLiteral(ODOMICE_CLI), cal, out, QStringLiteral(ODOMICE_REMOTE_NODE_DIR), summary, done)
          .arg(done_poses);
  Served s;
  s.run = bed.run_shell(script, 30000);
  QFile f(summary);
  if (!f.open(QIODevice::ReadOnly)) return s;
  s.summary = QJsonDocument::fromJson(f.readAll()).object();
  for (const QJsonValue& v : s.summary.value(QStringLiteral("devices")).toArray()) {
    const QJsonObject d = v.toObject();
    DeviceInfo info;
    info.name = d.value(QStringLiteral("name")).toString().toStdString();
    info.port = d.value(QStringLiteral("port")).toString().toStdString();
    info.node = d.value(QStringLiteral("node")).toString().toStdString();
    s.devices.push_back(info);
  }
  for (const QJsonValue& v : s.summary.value(QStringLiteral("frame_log")).toArray()) {
    const QJsonArray a = v.toArray();
    Frame fr;
    fr.t_us = a[0].toInteger();
    fr.device = static_cast<odomice::DeviceIndex>(a[1].toInt());
    fr.kind = kind_of(a[2].toString());
    fr.dx = a[3].toInt();
    fr.dy = a[4].toInt();
    s.frames.push_back(fr);
  }
  for (const QJsonValue& v : s.summary.value(QStringLiteral("pose_log")).toArray()) {
    const QJsonArray a = v.toArray();
    const std::int64_t t_us = a[0].toInteger() * 1'000'000 + std::llround(a[1].toDouble() * 1e-3);
    s.last_pose = pose_of(a[2].toDouble(), a[3].toDouble(), a[4].toDouble(), a[5].toDouble());
    s.poses[t_us] = s.last_pose;
  }
  return s;
}

// Every step the estimator closes on the client's frames (arrival order =
// the order serve pushed them) was served, with the same pose to rounding
// (the JSON carries shortest round-trip doubles; φ goes through a
// quaternion: 1e-12). Steps serve closed after the last frame while the
// mice stood still (the idle advance) hold the last pose and are not
// compared. Returns the replayed final pose.
Pose2 check_served_equals_offline(const Served& s, const QString& cal) {
  std::string error;
  const auto steps = replay_frames(cal, s.devices, s.frames, &error);
  if (steps.empty()) {
    QTest::qFail(qPrintable(QStringLiteral("offline replay: %1").arg(QString::fromStdString(error))), __FILE__,
                 __LINE__);
    return {};
  }
  for (const ReplayedStep& step : steps) {
    const std::int64_t t_us = std::llround(step.t_s * 1e6);
    const auto it = s.poses.find(t_us);
    if (it == s.poses.end() || pose_distance(it->second, step.pose) > 1e-12) {
      QTest::qFail(qPrintable(QStringLiteral("step at %1 s: offline %2 %3 %4, served %5")
                                  .arg(step.t_s, 0, 'f', 6)
                                  .arg(step.pose.x_m)
                                  .arg(step.pose.y_m)
                                  .arg(step.pose.phi_rad)
                                  .arg(it == s.poses.end() ? QStringLiteral("none")
                                                           : QStringLiteral("%1 %2 %3")
                                                                 .arg(it->second.x_m)
                                                                 .arg(it->second.y_m)
                                                                 .arg(it->second.phi_rad))),
                   __FILE__, __LINE__);
      return steps.back().pose;
    }
  }
  return steps.back().pose;
}

// The served end is the offline replay's (`offline`) to rounding; the same
// frames in stamp order (what a kernel delivers: a frame is readable once
// stamped) end on the push to 1e-9; the served pose, which also carries
// umockdev's delivery order, within the loose bound.
void check_end(const Served& s, const Pose2& offline, const QString& cal) {
  const Pose2 end = s.last_pose;
  QVERIFY2(pose_distance(end, offline) < 1e-12,
           qPrintable(QStringLiteral("served end %1 %2 %3, offline %4 %5 %6")
                          .arg(end.x_m).arg(end.y_m).arg(end.phi_rad)
                          .arg(offline.x_m).arg(offline.y_m).arg(offline.phi_rad)));
  const auto ideal = replay_frames(cal, s.devices, sorted_by_stamp(s.frames));
  QVERIFY(!ideal.empty());
  const Pose2 id = ideal.back().pose;
  qInfo("served end x %.6f y %.6f phi %.6f, frames up to %.1f ms late; the same frames in stamp order: %.9f %.9f %.9f",
        end.x_m, end.y_m, end.phi_rad, max_lateness_us(s.frames) * 1e-3, id.x_m, id.y_m, id.phi_rad);
  QVERIFY2(pose_distance(id, Pose2{kPushLengthM, 0.0, 0.0}) < 1e-9,
           qPrintable(QStringLiteral("stamp order: end %1 %2 %3").arg(id.x_m).arg(id.y_m).arg(id.phi_rad)));
  QVERIFY2(std::abs(end.x_m - kPushLengthM) < kLivePushBoundM && std::abs(end.y_m) < kLivePushBoundM &&
               std::abs(end.phi_rad) < kLivePushBoundRad,
           qPrintable(QStringLiteral("served end %1 %2 %3").arg(end.x_m).arg(end.y_m).arg(end.phi_rad)));
}

}  // namespace

class TestRemoteLive : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    if (QStandardPaths::findExecutable(QStringLiteral("node")).isEmpty() ||
        !QFile::exists(QStringLiteral(ODOMICE_REMOTE_NODE_DIR "/node_modules/@foxglove/ws-protocol/package.json")))
      QSKIP("node / tests/remote/node/node_modules missing: run scripts/install-deps.sh");
  }

  // Done 30 poses after the last motion frame: serve closed the steps
  // holding it (200 ms behind the still mice) and the client has them.
  void live_mice_are_served() {
    const Bed bed(push_mice(), push_motion(2'600'000));
    const QString cal = bed.push_calibration();
    const Served s = serve_push(bed, cal, 30);
    QVERIFY2(s.run.exit_code == 0, s.run.err.constData());
    QVERIFY2(!s.summary.isEmpty(), s.run.err.constData());

    // Frame counts and sums are integers passed through: exact.
    const QJsonObject frames = s.summary.value(QStringLiteral("frames")).toObject();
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
    const QJsonObject first = s.summary.value(QStringLiteral("first")).toObject()
                                  .value(QStringLiteral("/odomice/frames")).toObject();
    QCOMPARE(first.value(QStringLiteral("devices")).toArray().size(), 3);
    QCOMPARE(first.value(QStringLiteral("frames")).toArray().size(), 0);
    const QJsonObject counts = s.summary.value(QStringLiteral("counts")).toObject();
    QVERIFY(counts.value(QStringLiteral("/odomice/pose")).toInt() > 100);  // ~120 steps of 10 ms
    QVERIFY(counts.value(QStringLiteral("/odomice/health")).toInt() > 5);

    const Pose2 offline = check_served_equals_offline(s, cal);
    if (QTest::currentTestFailed()) return;
    check_end(s, offline, cal);
    if (QTest::currentTestFailed()) return;
    QVERIFY2(s.run.err.contains("client 1 (") && s.run.err.contains(" 0 dropped"), s.run.err.constData());
  }

  // SIGTERM as soon as the client has the 450th motion frame: the steps
  // holding the last ~13 ms of the push (one report period + the reorder
  // window) are still open then, and serve closes the steps of still mice
  // only 200 ms behind, so they exist only through estimator.finish() on
  // the stop path. They must be served before the close: every step the
  // estimator closes on the client's frames, the last one included.
  void sigterm_right_after_the_push_serves_the_last_steps() {
    const Bed bed(push_mice(), push_motion(2'600'000));
    const QString cal = bed.push_calibration();
    const Served s = serve_push(bed, cal, 0);
    QVERIFY2(s.run.exit_code == 0, s.run.err.constData());
    QVERIFY2(!s.summary.isEmpty(), s.run.err.constData());
    QCOMPARE(s.frames.size(), std::size_t{450});
    const Pose2 offline = check_served_equals_offline(s, cal);
    if (QTest::currentTestFailed()) return;
    // The premise: serve had not closed the last steps itself (its idle
    // advance, ~210 ms after the last frame, then goes on with empty steps
    // past the push): the served poses end with the push's last step.
    const auto steps = replay_frames(cal, s.devices, s.frames);
    const std::int64_t last_step_us = std::llround(steps.back().t_s * 1e6);
    QVERIFY2(s.poses.rbegin()->first == last_step_us,
             qPrintable(QStringLiteral("served poses go on to %1 s past the push's last step %2 s: the idle advance "
                                       "closed the last steps before SIGTERM (a machine too slow for this test)")
                            .arg(s.poses.rbegin()->first * 1e-6, 0, 'f', 3)
                            .arg(last_step_us * 1e-6, 0, 'f', 3)));
    check_end(s, offline, cal);
    if (QTest::currentTestFailed()) return;
    QVERIFY2(s.run.err.contains(" 0 dropped"), s.run.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestRemoteLive)
#include "tst_remote_live.moc"
