// SPDX-License-Identifier: MIT
// `odomice track -o RUN.mcap` read back with an independent MCAP reader: the
// npm package @mcap/core (McapIndexedReader with every CRC checked, and
// McapStreamReader) under Node.js, through tests/interop/node/read_mcap.js,
// with the npm package fzstd decompressing the zstd chunks.
// The truth is the same run as CSV (`odomice track -o POSES.csv`) and the
// recording itself (`odomice info --json`).
#include <QJsonArray>
#include <QJsonDocument>
#include <QFileInfo>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

#include "odomice/estimator.hpp"
#include "odomice/pose_csv.hpp"
#include "process_run.hpp"

namespace {

using odomice::test::Run;

// Waited for up to 100 s: node reads every chunk of the export with its CRC.
Run run(const QString& program, const QStringList& args) { return odomice::test::run_process(program, args, 100000); }
Run run_cli(const QStringList& args) { return run(QStringLiteral(ODOMICE_CLI), args); }

double angle_difference(double a, double b) {
  return std::remainder(a - b, 2 * std::numbers::pi);
}

}  // namespace

class TestMcapInterop : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

 private slots:
  void initTestCase() {
    if (QStandardPaths::findExecutable(QStringLiteral("node")).isEmpty())
      QSKIP("node is not installed (scripts/install-deps.sh installs nodejs)");
    QVERIFY2(QFile::exists(QStringLiteral(ODOMICE_INTEROP_NODE_DIR "/node_modules/@mcap/core/package.json")),
             "@mcap/core is missing: run `npm ci` in tests/interop/node (scripts/install-deps.sh does)");
  }

  void export_reads_back_in_mcap_core_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<QString>("mice");
    // A faulty mouse (outliers flagged) and the three-mouse 125 Hz robot.
    QTest::newRow("umbmark-cw, one faulty mouse")
        << QStringLiteral("umbmark-cw") << QStringLiteral(ODOMICE_RESOURCES_DIR "/mice/four-one-faulty.json");
    QTest::newRow("arcs, three ideal mice at 125 Hz")
        << QStringLiteral("arcs") << QStringLiteral(ODOMICE_RESOURCES_DIR "/mice/three-ideal-125hz.json");
  }
  void export_reads_back_in_mcap_core() {
    QFETCH(QString, scenario);
    QFETCH(QString, mice);
    const QString rec = path("run.yaml"), csv = path("run.csv"), mcap = path("run.mcap");
    Run sim = run_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), scenario,
                       QStringLiteral("--mice"), mice, QStringLiteral("--seed"), QStringLiteral("7"),
                       QStringLiteral("-o"), rec});
    QVERIFY2(sim.exit_code == 0, sim.err.constData());
    Run track_csv = run_cli({QStringLiteral("track"), QStringLiteral("--params"), mice, rec,
                             QStringLiteral("-o"), csv});
    QVERIFY2(track_csv.exit_code == 0, track_csv.err.constData());
    Run track_mcap = run_cli({QStringLiteral("track"), QStringLiteral("--params"), mice, rec,
                              QStringLiteral("-o"), mcap});
    QVERIFY2(track_mcap.exit_code == 0, track_mcap.err.constData());
    Run info = run_cli({QStringLiteral("info"), QStringLiteral("--json"), rec});
    QVERIFY2(info.exit_code == 0, info.err.constData());

    Run read = run(QStringLiteral("node"),
                   {QStringLiteral(ODOMICE_INTEROP_NODE_DIR "/read_mcap.js"), mcap});
    QVERIFY2(read.exit_code == 0, read.err.constData());
    const QJsonObject got = QJsonDocument::fromJson(read.out).object();
    const QJsonObject topics = got[QStringLiteral("topics")].toObject();

    auto poses = odomice::read_pose_csv(csv.toStdString());
    QVERIFY2(poses.ok(), poses.ok() ? "" : poses.error().message.c_str());
    const qint64 steps = qint64(poses->size());
    QVERIFY2(steps > 1000, "the scenario should drive for more than 10 s");
    const int mouse_count =
        QJsonDocument::fromJson(run(QStringLiteral("cat"), {mice}).out)[QStringLiteral("mice")].toArray().size();

    // One message per estimator step on the pose, tf, health and each mouse's
    // track — as many as the CSV has rows.
    const auto count = [&](const QString& topic) { return topics[topic][QStringLiteral("count")].toInteger(-1); };
    QCOMPARE(count(QStringLiteral("/odomice/pose")), steps);
    QCOMPARE(count(QStringLiteral("/tf")), steps);
    QCOMPARE(count(QStringLiteral("/odomice/health")), steps);
    for (int i = 0; i < mouse_count; ++i)
      QCOMPARE(count(QStringLiteral("/odomice/mice/%1/pose").arg(i)), steps);
    QCOMPARE(topics.size(), 4 + mouse_count);

    // Each of those messages at its step's time (the CSV's t, µs-rounded ns):
    // the indexed read of zstd chunks through their message indexes put
    // every message on the right channel at the right log time.
    for (const QString& topic : topics.keys()) {
      if (topic == QStringLiteral("/odomice/frames")) continue;
      const QJsonArray times = topics[topic][QStringLiteral("logTimesNs")].toArray();
      QCOMPARE(times.size(), steps);
      for (qint64 k = 0; k < steps; ++k)
        QVERIFY2(times[k].toString().toLongLong() == std::llround((*poses)[std::size_t(k)].t_s * 1e6) * 1000,
                 qPrintable(QStringLiteral("%1 message %2 at %3 ns").arg(topic).arg(k).arg(times[k].toString())));
    }

    // zstd chunks (the default), several of them, that shrank the records
    // well; the indexed read of one topic over a time window found messages.
    const QJsonObject chunks = got[QStringLiteral("chunkIndexes")].toObject();
    QCOMPARE(chunks[QStringLiteral("compressions")].toArray(), QJsonArray{QStringLiteral("zstd")});
    QVERIFY2(got[QStringLiteral("chunks")].toInteger() >= 2, "one chunk: the size threshold did not split");
    const qint64 compressed = chunks[QStringLiteral("compressedBytes")].toInteger();
    const qint64 uncompressed = chunks[QStringLiteral("uncompressedBytes")].toInteger();
    QVERIFY2(compressed * 4 < uncompressed, qPrintable(QStringLiteral("%1 of %2 bytes").arg(compressed).arg(uncompressed)));
    QVERIFY2(QFileInfo(mcap).size() * 3 < uncompressed, qPrintable(QString::number(QFileInfo(mcap).size())));
    QVERIFY(got[QStringLiteral("windowed")][QStringLiteral("count")].toInteger() > steps / 4);

    // Schemas and encodings as Foxglove expects them.
    QCOMPARE(topics[QStringLiteral("/odomice/pose")][QStringLiteral("schema")].toString(),
             QStringLiteral("foxglove.PoseInFrame"));
    QCOMPARE(topics[QStringLiteral("/tf")][QStringLiteral("schema")].toString(),
             QStringLiteral("foxglove.FrameTransform"));
    for (const QString& topic : topics.keys()) {
      QCOMPARE(topics[topic][QStringLiteral("schemaEncoding")].toString(), QStringLiteral("jsonschema"));
      QCOMPARE(topics[topic][QStringLiteral("messageEncoding")].toString(), QStringLiteral("json"));
    }

    // Every motion frame of the recording, per device, is in the raw frames.
    const QJsonArray devices = QJsonDocument::fromJson(info.out)[QStringLiteral("devices")].toArray();
    const QJsonArray per_device = got[QStringLiteral("frames")][QStringLiteral("perDevice")].toArray();
    QCOMPARE(per_device.size(), devices.size());
    for (qsizetype d = 0; d < devices.size(); ++d)
      QCOMPARE(per_device[d].toInteger(), devices[d][QStringLiteral("frames")].toInteger());
    // Batches of 10 ms of stream time: at least one per 10 ms the mice moved.
    const double duration_s = devices[0][QStringLiteral("duration_s")].toDouble();
    QVERIFY2(count(QStringLiteral("/odomice/frames")) >= qint64(duration_s / 0.010 * 0.5),
             qPrintable(QStringLiteral("%1 batches in %2 s").arg(count(QStringLiteral("/odomice/frames"))).arg(duration_s)));

    // The final pose equals the CSV's last row. The CSV prints x, y, φ with
    // %.9g (relative rounding ≤ 5e-9) and t with 6 decimals (µs, the
    // stream's resolution); the MCAP holds doubles and the µs-rounded ns.
    const odomice::TimedPose& last = poses->back();
    const QJsonObject pose = topics[QStringLiteral("/odomice/pose")][QStringLiteral("last")].toObject();
    const QJsonObject position = pose[QStringLiteral("pose")][QStringLiteral("position")].toObject();
    const QJsonObject q = pose[QStringLiteral("pose")][QStringLiteral("orientation")].toObject();
    const double x = position[QStringLiteral("x")].toDouble(), y = position[QStringLiteral("y")].toDouble();
    const double phi = 2 * std::atan2(q[QStringLiteral("z")].toDouble(), q[QStringLiteral("w")].toDouble());
    const auto tol = [](double v) { return 5e-9 * std::max(1.0, std::abs(v)) + 1e-12; };
    QVERIFY2(std::abs(x - last.pose.x_m) <= tol(last.pose.x_m), qPrintable(QString::number(x - last.pose.x_m)));
    QVERIFY2(std::abs(y - last.pose.y_m) <= tol(last.pose.y_m), qPrintable(QString::number(y - last.pose.y_m)));
    QVERIFY2(std::abs(angle_difference(phi, last.pose.phi_rad)) <= tol(last.pose.phi_rad),
             qPrintable(QString::number(angle_difference(phi, last.pose.phi_rad))));
    const qint64 t_ns = topics[QStringLiteral("/odomice/pose")][QStringLiteral("lastLogTimeNs")].toString().toLongLong();
    QCOMPARE(t_ns, std::llround(last.t_s * 1e6) * 1000);
    const QJsonObject stamp = pose[QStringLiteral("timestamp")].toObject();
    QCOMPARE(stamp[QStringLiteral("sec")].toInteger() * 1'000'000'000 + stamp[QStringLiteral("nsec")].toInteger(), t_ns);

    // The tf carries the same pose as /odomice/pose.
    const QJsonObject tf = topics[QStringLiteral("/tf")][QStringLiteral("last")].toObject();
    QCOMPARE(tf[QStringLiteral("translation")][QStringLiteral("x")].toDouble(), x);
    QCOMPARE(tf[QStringLiteral("child_frame_id")].toString(), QStringLiteral("robot"));

    // Health names every calibrated mouse, with a status of the enum.
    const QJsonArray health =
        topics[QStringLiteral("/odomice/health")][QStringLiteral("last")][QStringLiteral("mice")].toArray();
    QCOMPARE(health.size(), mouse_count);
    const QStringList states{QStringLiteral("ok"),      QStringLiteral("outlier"), QStringLiteral("silent"),
                             QStringLiteral("dropped"), QStringLiteral("removed"), QStringLiteral("saturated"),
                             QStringLiteral("noisy")};
    for (const auto& m : health) QVERIFY(states.contains(m[QStringLiteral("status")].toString()));

    // Over the whole run (read_mcap.js checked every message's reason and
    // coasted flag): each mouse's statuses, one reason each, a speed, and
    // the calibration's limit (these files name none: 0.7 m/s).
    const QJsonObject summary = got[QStringLiteral("health")].toObject();
    QCOMPARE(summary[QStringLiteral("messages")].toInteger(), steps);
    const QJsonArray per_mouse = summary[QStringLiteral("perMouse")].toArray();
    QCOMPARE(per_mouse.size(), mouse_count);
    const bool faulty = mice.endsWith(QStringLiteral("four-one-faulty.json"));
    for (int i = 0; i < mouse_count; ++i) {
      const QJsonObject m = per_mouse[i].toObject();
      const QJsonObject statuses = m[QStringLiteral("statuses")].toObject();
      for (const QString& s : statuses.keys()) QVERIFY2(states.contains(s), qPrintable(s));
      QCOMPARE(m[QStringLiteral("limitsMps")].toArray(), QJsonArray{0.7});
      QVERIFY2(m[QStringLiteral("maxSensorSpeedMps")].toDouble() > 0.05 &&
                   m[QStringLiteral("maxSensorSpeedMps")].toDouble() < 3.0,
               qPrintable(QString::number(m[QStringLiteral("maxSensorSpeedMps")].toDouble())));
      const qint64 ok = statuses[QStringLiteral("ok")].toInteger();
      qInfo("mouse %d: %s", i + 1, QJsonDocument(statuses).toJson(QJsonDocument::Compact).constData());
      // Mouse 3 of four-one-faulty.json reads 20 % long: flagged through
      // most of the run (the outliers show as such); every other mouse ok.
      if (faulty && i == 2) {
        QVERIFY2(ok < steps / 3, qPrintable(QString::number(ok)));
        QVERIFY(statuses[QStringLiteral("outlier")].toInteger() > 0);
        QCOMPARE(m[QStringLiteral("reasons")][QStringLiteral("outlier")].toString(),
                 QString::fromUtf8(odomice::explain(odomice::MouseHealth::outlier)));
      } else {
        QVERIFY2(ok > steps * 95 / 100, qPrintable(QString::number(ok)));
      }
    }
    QCOMPARE(summary[QStringLiteral("coasted")].toInteger(), 0);  // always a good mouse to trust
  }

  void live_tracking_to_mcap_is_refused_clearly() {
    Run r = run_cli({QStringLiteral("track"), QStringLiteral("--params"),
                     QStringLiteral(ODOMICE_RESOURCES_DIR "/mice/default.json"), QStringLiteral("-o"),
                     path("live.mcap")});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("live.mcap: MCAP export of live tracking is not supported"),
             r.err.constData());
    QVERIFY(!QFile::exists(path("live.mcap")));
  }
};

QTEST_GUILESS_MAIN(TestMcapInterop)
#include "tst_mcap_interop.moc"
