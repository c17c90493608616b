// SPDX-License-Identifier: MIT
// End-to-end tests of `odomice serve` (docs/remote-protocol.md) with a real,
// independent client: @foxglove/ws-protocol's FoxgloveClient under Node.js
// (tests/remote/node/client.js), plus a hand-made raw socket client for what
// no polite client does (stall, binary garbage). Loopback only, port 0.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <memory>

#include "process_run.hpp"
#include "raw_ws_client.hpp"

namespace {

QString resource(const char* rel) { return QStringLiteral(ODOMICE_RESOURCES_DIR "/") + QString::fromLatin1(rel); }

using Run = odomice::test::TextRun;

// `odomice ARGS`, killed after 120 s.
Run run_cli(const QStringList& args) {
  return odomice::test::as_text(odomice::test::run_process(QStringLiteral(ODOMICE_CLI), args, 120000));
}

// A running `odomice serve` on an ephemeral loopback port.
struct Server {
  std::unique_ptr<QProcess> process = std::make_unique<QProcess>();
  quint16 port = 0;
  QString err;  // stderr, after finish()

  bool start(const QStringList& args, QString* why) {
    process->start(QStringLiteral(ODOMICE_CLI),
                   QStringList{QStringLiteral("serve"), QStringLiteral("--listen"), QStringLiteral("127.0.0.1:0")} + args);
    // The first stdout line names the bound port.
    QByteArray out;
    QDeadlineTimer deadline(30000);
    while (!out.contains('\n') && !deadline.hasExpired()) {
      if (process->state() == QProcess::NotRunning) break;
      process->waitForReadyRead(100);
      out += process->readAllStandardOutput();
    }
    const auto m = QRegularExpression(QStringLiteral("ws://127\\.0\\.0\\.1:(\\d+) ")).match(QString::fromUtf8(out));
    if (!m.hasMatch()) {
      *why = QStringLiteral("no listening line: ") + QString::fromUtf8(out) +
             QString::fromUtf8(process->readAllStandardError());
      return false;
    }
    port = static_cast<quint16>(m.captured(1).toUInt());
    return true;
  }
  int finish(int timeout_ms = 60000) {
    if (!process->waitForFinished(timeout_ms)) return -1;
    err = QString::fromUtf8(process->readAllStandardError());
    return process->exitStatus() == QProcess::NormalExit ? process->exitCode() : -1;
  }
};

struct ClientSummary {
  qint64 sent = -1;
  qint64 dropped = -1;
};
// "odomice: client N (...): S messages sent, D dropped, ..." from serve's stderr.
ClientSummary client_summary(const QString& err, int id) {
  const QRegularExpression re(QStringLiteral("client %1 \\([^)]*\\): (\\d+) messages sent, (\\d+) dropped").arg(id));
  const auto m = re.match(err);
  if (!m.hasMatch()) return {};
  return {m.captured(1).toLongLong(), m.captured(2).toLongLong()};
}

struct Replay {
  int steps = -1;
  double wall_s = -1;
  double max_lag_ms = -1;
};
Replay replay_line(const QString& err) {
  const auto m = QRegularExpression(QStringLiteral("replay: (\\d+) steps in ([0-9.]+) s \\(speed [^)]*\\), max lag ([0-9.]+) ms"))
                     .match(err);
  if (!m.hasMatch()) return {};
  return {m.captured(1).toInt(), m.captured(2).toDouble(), m.captured(3).toDouble()};
}

// node tests/remote/node/client.js URL ... --out FILE
struct NodeClient {
  std::unique_ptr<QProcess> process = std::make_unique<QProcess>();
  QString out_file;
  void start(quint16 port, const QStringList& args, const QString& out) {
    out_file = out;
    process->start(QStringLiteral("node"),
                   QStringList{QStringLiteral(ODOMICE_REMOTE_NODE_DIR "/client.js"),
                               QStringLiteral("ws://127.0.0.1:%1").arg(port)} +
                       args + QStringList{QStringLiteral("--timeout-s"), QStringLiteral("60"), QStringLiteral("--out"), out});
  }
  QJsonObject finish() {
    if (!process->waitForFinished(90000)) return {};
    QFile f(out_file);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object();
  }
};

struct CsvEnd {
  int rows = 0;
  QStringList last;  // t_s, x_m, y_m, phi_rad as printed
};
CsvEnd csv_end(const QString& csv) {
  CsvEnd end;
  const QStringList lines = csv.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  end.rows = static_cast<int>(lines.size()) - 1;  // minus the header
  if (!lines.isEmpty()) end.last = lines.back().split(QLatin1Char(',')).mid(0, 4);
  return end;
}

QString g9(double v) { return QString::asprintf("%.9g", v); }

}  // namespace

class TestRemoteServe : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString params_ = resource("mice/default.json");
  QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

  void simulate(const char* scenario, const char* file, const QStringList& extra = {}) {
    Run sim = run_cli(QStringList{QStringLiteral("simulate"), QStringLiteral("--scenario"), QString::fromLatin1(scenario),
                                  QStringLiteral("--mice"), params_, QStringLiteral("--seed"), QStringLiteral("3"),
                                  QStringLiteral("-o"), path(file)} + extra);
    QVERIFY2(sim.exit_code == 0, qPrintable(sim.err));
  }
  CsvEnd track(const char* file, const QStringList& extra = {}) {
    Run t = run_cli(QStringList{QStringLiteral("track"), QStringLiteral("--params"), params_} + extra +
                    QStringList{path(file)});
    if (t.exit_code != 0) qWarning("track failed: %s", qPrintable(t.err));
    return csv_end(t.out);
  }

 private slots:
  void initTestCase() {
    if (QStandardPaths::findExecutable(QStringLiteral("node")).isEmpty())
      QSKIP("node is not installed (scripts/install-deps.sh installs it)");
    if (!QFile::exists(QStringLiteral(ODOMICE_REMOTE_NODE_DIR "/node_modules/@foxglove/ws-protocol/package.json")))
      QSKIP("tests/remote/node/node_modules missing: run scripts/install-deps.sh (npm ci)");
    QVERIFY(dir_.isValid());
    simulate("forward", "forward.yaml");
  }

  // The independent client receives every pose of the replay, and the last
  // one is `odomice track`'s final pose on the same recording. Both run the
  // same estimator on the same frames, so the numbers are identical; the
  // JSON carries 17 significant digits (exact doubles), the CSV 9, so x and
  // y must print identically at %.9g. The heading travels as a quaternion:
  // 2·atan2(z, w) recovers φ to ~1e-16 rad, far below the CSV's 9 digits,
  // so |Δφ| <= 1e-9·max(1, |φ|) (the %.9g rounding) is the bound.
  void poses_match_track() {
    // 20 ms steps: both channels' messages (one pose and one /tf per step)
    // must fit one client queue (1024, drop oldest) at --speed 0, however
    // slowly the client drains it on a loaded machine.
    const QStringList period{QStringLiteral("--period-ms"), QStringLiteral("20")};
    const CsvEnd truth = track("forward.yaml", period);
    QVERIFY(truth.rows > 100);
    QVERIFY2(2 * truth.rows < 1000, "the recording must fit one client queue (1024) at --speed 0");

    Server server;
    QString why;
    QVERIFY2(server.start({QStringLiteral("--params"), params_, QStringLiteral("--period-ms"), QStringLiteral("20"),
                           QStringLiteral("--speed"), QStringLiteral("0"),
                           QStringLiteral("--exit-at-end"), QStringLiteral("--wait-for-subscribers"), QStringLiteral("1"),
                           path("forward.yaml")},
                          &why),
             qPrintable(why));
    NodeClient client;
    client.start(server.port, {QStringLiteral("--subscribe"), QStringLiteral("/odomice/pose,/tf")}, path("poses.json"));
    const QJsonObject s = client.finish();
    QCOMPARE(server.finish(), 0);
    QVERIFY2(!s.isEmpty(), qPrintable(QString::fromUtf8(client.process->readAllStandardError())));
    QVERIFY2(s.value(QStringLiteral("closed")).toBool(), "the server closes the connection at the end");
    QCOMPARE(s.value(QStringLiteral("errors")).toArray().size(), 0);

    const QJsonObject info = s.value(QStringLiteral("serverInfo")).toObject();
    QCOMPARE(info.value(QStringLiteral("name")).toString(), QStringLiteral("odomice"));
    QCOMPARE(info.value(QStringLiteral("capabilities")).toArray().size(), 0);
    QCOMPARE(s.value(QStringLiteral("channels")).toArray().size(), 5);

    const QJsonObject counts = s.value(QStringLiteral("counts")).toObject();
    QCOMPARE(counts.value(QStringLiteral("/odomice/pose")).toInt(), truth.rows);
    QCOMPARE(counts.value(QStringLiteral("/tf")).toInt(), truth.rows);
    QVERIFY(s.value(QStringLiteral("log_time_ordered")).toObject().value(QStringLiteral("/odomice/pose")).toBool());
    QCOMPARE(client_summary(server.err, 1).dropped, 0);

    const QJsonObject last = s.value(QStringLiteral("last")).toObject().value(QStringLiteral("/odomice/pose")).toObject();
    const QJsonObject pos = last.value(QStringLiteral("pose")).toObject().value(QStringLiteral("position")).toObject();
    const QJsonObject q = last.value(QStringLiteral("pose")).toObject().value(QStringLiteral("orientation")).toObject();
    const QJsonObject ts = last.value(QStringLiteral("timestamp")).toObject();
    const double t_s = ts.value(QStringLiteral("sec")).toDouble() + ts.value(QStringLiteral("nsec")).toDouble() * 1e-9;
    QCOMPARE(QString::asprintf("%.6f", t_s), truth.last[0]);
    QCOMPARE(g9(pos.value(QStringLiteral("x")).toDouble()), truth.last[1]);
    QCOMPARE(g9(pos.value(QStringLiteral("y")).toDouble()), truth.last[2]);
    const double phi = 2 * std::atan2(q.value(QStringLiteral("z")).toDouble(), q.value(QStringLiteral("w")).toDouble());
    const double phi_csv = truth.last[3].toDouble();
    QVERIFY2(std::abs(phi - phi_csv) <= 1e-9 * std::max(1.0, std::abs(phi_csv)),
             qPrintable(QStringLiteral("phi %1 vs track %2").arg(phi, 0, 'g', 17).arg(truth.last[3])));
    const QJsonObject tf = s.value(QStringLiteral("last")).toObject().value(QStringLiteral("/tf")).toObject();
    QCOMPARE(tf.value(QStringLiteral("translation")).toObject().value(QStringLiteral("x")).toDouble(),
             pos.value(QStringLiteral("x")).toDouble());
    QCOMPARE(tf.value(QStringLiteral("child_frame_id")).toString(), QStringLiteral("robot"));
  }

  // /odomice/health over the wire: four-one-faulty.json's mouse 3 (20 %
  // long) is named with its state and reason, every mouse with its sensor
  // speed and the limit it is held to, and each message with `coasted`.
  void health_names_the_faulty_mouse() {
    const QString faulty = resource("mice/four-one-faulty.json");
    Run sim = run_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("forward"),
                       QStringLiteral("--mice"), faulty, QStringLiteral("--seed"), QStringLiteral("3"),
                       QStringLiteral("-o"), path("faulty.yaml")});
    QVERIFY2(sim.exit_code == 0, qPrintable(sim.err));
    Server server;
    QString why;
    QVERIFY2(server.start({QStringLiteral("--params"), faulty, QStringLiteral("--speed"), QStringLiteral("0"),
                           QStringLiteral("--exit-at-end"), QStringLiteral("--wait-for-subscribers"), QStringLiteral("1"),
                           path("faulty.yaml")},
                          &why),
             qPrintable(why));
    NodeClient client;
    client.start(server.port, {QStringLiteral("--subscribe"), QStringLiteral("/odomice/health")}, path("health.json"));
    const QJsonObject s = client.finish();
    QCOMPARE(server.finish(), 0);
    QVERIFY2(!s.isEmpty(), qPrintable(QString::fromUtf8(client.process->readAllStandardError())));
    QCOMPARE(s.value(QStringLiteral("errors")).toArray().size(), 0);
    const int messages = s.value(QStringLiteral("counts")).toObject().value(QStringLiteral("/odomice/health")).toInt();
    QVERIFY2(messages > 20, qPrintable(QString::number(messages)));  // 10 Hz over a few seconds
    const QJsonObject h = s.value(QStringLiteral("health")).toObject();
    QCOMPARE(h.value(QStringLiteral("coasted_missing")).toInt(), 0);
    QCOMPARE(h.value(QStringLiteral("coasted")).toInt(), 0);
    const QJsonObject statuses = h.value(QStringLiteral("statuses")).toObject();
    QCOMPARE(statuses.size(), 4);
    qInfo("statuses per mouse: %s", QJsonDocument(statuses).toJson(QJsonDocument::Compact).constData());
    for (int i = 0; i < 4; ++i) {
      const QString key = QString::number(i);
      const QJsonObject st = statuses.value(key).toObject();
      const int ok = st.value(QStringLiteral("ok")).toInt();
      if (i == 2) {
        QVERIFY2(st.value(QStringLiteral("outlier")).toInt() > messages / 3, qPrintable(QString::number(ok)));
      } else {
        QVERIFY2(ok > messages * 9 / 10, qPrintable(QString::number(ok)));
      }
      QCOMPARE(h.value(QStringLiteral("max_speed_mps")).toObject().value(key).toArray(), QJsonArray{0.7});
      const double fastest = h.value(QStringLiteral("max_sensor_speed_mps")).toObject().value(key).toDouble();
      QVERIFY2(fastest > 0.05 && fastest < 2.0, qPrintable(QString::number(fastest)));
    }
    const QJsonObject reasons = h.value(QStringLiteral("reasons")).toObject();
    QCOMPARE(reasons.value(QStringLiteral("outlier")).toString(),
             QStringLiteral("disagrees with the other mice in this step and is left out of it"));
    QCOMPARE(reasons.value(QStringLiteral("ok")).toString(), QStringLiteral("agrees with the other mice"));
  }

  // One viewer stalls (a raw client with a 4 KiB receive buffer that never
  // reads after subscribing to everything), another reads /odomice/pose.
  // The reader still gets every pose, the replay keeps its real-time
  // schedule, and the stalled viewer's drops are counted (stderr, stats).
  void stalled_client_does_not_slow_the_robot() {
    simulate("arcs", "long.yaml", {QStringLiteral("--duration"), QStringLiteral("60")});
    const CsvEnd truth = track("long.yaml");
    QVERIFY(truth.rows > 5000);
    const double stream_s = truth.last[0].toDouble();
    const double speed = 20.0;
    const QStringList common{QStringLiteral("--params"), params_, QStringLiteral("--speed"), QString::number(speed),
                             QStringLiteral("--exit-at-end"), path("long.yaml")};

    // Baseline: the same replay with nobody connected.
    Server alone;
    QString why;
    QVERIFY2(alone.start(common, &why), qPrintable(why));
    QCOMPARE(alone.finish(), 0);
    const Replay base = replay_line(alone.err);
    QVERIFY2(base.steps == truth.rows, qPrintable(alone.err));

    Server server;
    QVERIFY2(server.start(QStringList{QStringLiteral("--wait-for-subscribers"), QStringLiteral("2")} + common, &why),
             qPrintable(why));
    RawWsClient stalled;
    std::string error;
    QVERIFY2(stalled.connect_and_handshake(server.port, 4096, &error), error.c_str());
    QVERIFY(stalled.send_frame(0x1, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1},)"
                                    R"({"id":2,"channelId":2},{"id":3,"channelId":3},{"id":4,"channelId":4},)"
                                    R"({"id":5,"channelId":5}]})"));
    NodeClient reader;
    reader.start(server.port, {QStringLiteral("--subscribe"), QStringLiteral("/odomice/pose,/odomice/stats")},
                 path("reader.json"));
    const QJsonObject s = reader.finish();
    QCOMPARE(server.finish(), 0);
    QVERIFY2(!s.isEmpty(), qPrintable(QString::fromUtf8(reader.process->readAllStandardError())));

    const Replay r = replay_line(server.err);
    qInfo("replay of %.1f s at speed %g: %.3f s alone (max lag %.1f ms), %.3f s with a stalled + a reading "
          "client (max lag %.1f ms)",
          stream_s, speed, base.wall_s, base.max_lag_ms, r.wall_s, r.max_lag_ms);
    QCOMPARE(r.steps, truth.rows);
    // The schedule is stream_s / speed (~3.1 s). 0.5 s covers start-up and a
    // loaded 2-core machine; an estimator waiting on the stalled socket
    // would never finish (its TCP window is shut for good).
    QVERIFY2(r.wall_s <= stream_s / speed + 0.5, qPrintable(server.err));
    QVERIFY2(r.max_lag_ms < 250.0, qPrintable(server.err));

    const QJsonObject counts = s.value(QStringLiteral("counts")).toObject();
    QCOMPARE(counts.value(QStringLiteral("/odomice/pose")).toInt(), truth.rows);
    const ClientSummary stalled_sum = client_summary(server.err, 1);
    const ClientSummary reader_sum = client_summary(server.err, 2);
    QVERIFY2(stalled_sum.dropped > 0, qPrintable(server.err));
    QCOMPARE(reader_sum.dropped, 0);
    // The reader saw the stall on /odomice/stats too.
    const QJsonArray clients = s.value(QStringLiteral("last")).toObject().value(QStringLiteral("/odomice/stats"))
                                   .toObject().value(QStringLiteral("clients")).toArray();
    QCOMPARE(clients.size(), 2);
    QCOMPARE(clients.at(0).toObject().value(QStringLiteral("id")).toInt(), 1);
    QVERIFY(clients.at(0).toObject().value(QStringLiteral("dropped_messages")).toInt() > 0);
    QCOMPARE(clients.at(1).toObject().value(QStringLiteral("dropped_messages")).toInt(), 0);
    qInfo("stalled client: %lld messages sent, %lld dropped", stalled_sum.sent, stalled_sum.dropped);

    // As fast as possible (--speed 0), alone and with only the stalled
    // client subscribed to pose, tf, health and frames. The difference is the JSON encoding
    // of four channels that nobody asked for when alone, and the network
    // thread's share of the 2 cores (measured 0.11 s vs 0.30 s for 6,100 steps); 4x + 1 s bounds
    // it, while a producer that waited on the shut TCP window would never end.
    const QStringList fast{QStringLiteral("--params"), params_, QStringLiteral("--speed"), QStringLiteral("0"),
                           QStringLiteral("--exit-at-end"), path("long.yaml")};
    Server fast_alone;
    QVERIFY2(fast_alone.start(fast, &why), qPrintable(why));
    QCOMPARE(fast_alone.finish(), 0);
    Server fast_stalled;
    QVERIFY2(fast_stalled.start(QStringList{QStringLiteral("--wait-for-subscribers"), QStringLiteral("1")} + fast, &why),
             qPrintable(why));
    RawWsClient stalled2;
    QVERIFY2(stalled2.connect_and_handshake(fast_stalled.port, 4096, &error), error.c_str());
    QVERIFY(stalled2.send_frame(0x1, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1},)"
                                     R"({"id":2,"channelId":2},{"id":3,"channelId":3},{"id":4,"channelId":4}]})"));
    QCOMPARE(fast_stalled.finish(), 0);
    const Replay fa = replay_line(fast_alone.err);
    const Replay fs = replay_line(fast_stalled.err);
    qInfo("--speed 0: %.3f s alone, %.3f s with a stalled client on pose, tf, health and frames (%lld dropped)", fa.wall_s,
          fs.wall_s, client_summary(fast_stalled.err, 1).dropped);
    QCOMPARE(fs.steps, truth.rows);
    QVERIFY2(fs.wall_s <= 4 * fa.wall_s + 1.0, qPrintable(fast_stalled.err));
    QVERIFY2(client_summary(fast_stalled.err, 1).dropped > 0, qPrintable(fast_stalled.err));
  }

  // Malformed, oversized, unknown and publish-attempt messages get status
  // replies and change nothing: the abusive client and a polite one both
  // receive every pose; binary garbage closes only the sender's connection.
  void bad_client_messages_are_refused() {
    const CsvEnd truth = track("forward.yaml");
    Server server;
    QString why;
    QVERIFY2(server.start({QStringLiteral("--params"), params_, QStringLiteral("--speed"), QStringLiteral("0"),
                           QStringLiteral("--exit-at-end"), QStringLiteral("--wait-for-subscribers"), QStringLiteral("2"),
                           path("forward.yaml")},
                          &why),
             qPrintable(why));
    // Binary garbage: a status reply, then a close frame (1003), nothing else.
    RawWsClient garbage;
    std::string error;
    QVERIFY2(garbage.connect_and_handshake(server.port, 0, &error), error.c_str());
    QVERIFY(garbage.send_frame(0x2, std::string("\x7f\x00\x01garbage", 10)));
    QStringList ops;
    RawWsClient::Frame frame;
    int close_code = -1;
    while (garbage.read_frame(frame, 10000)) {
      if (frame.opcode == 0x8) {
        close_code = frame.payload.size() >= 2
                         ? (static_cast<unsigned char>(frame.payload[0]) << 8) | static_cast<unsigned char>(frame.payload[1])
                         : 0;
        break;
      }
      ops << QJsonDocument::fromJson(QByteArray::fromStdString(frame.payload)).object().value(QStringLiteral("op")).toString();
    }
    QCOMPARE(ops, (QStringList{QStringLiteral("serverInfo"), QStringLiteral("advertise"), QStringLiteral("status")}));
    QCOMPARE(close_code, 1003);

    NodeClient abuser, polite;
    abuser.start(server.port, {QStringLiteral("--abuse"), QStringLiteral("--subscribe"), QStringLiteral("/odomice/pose")},
                 path("abuser.json"));
    polite.start(server.port, {QStringLiteral("--subscribe"), QStringLiteral("/odomice/pose")}, path("polite.json"));
    const QJsonObject a = abuser.finish();
    const QJsonObject p = polite.finish();
    QCOMPARE(server.finish(), 0);
    QVERIFY2(!a.isEmpty() && !p.isEmpty(), qPrintable(server.err));
    QCOMPARE(a.value(QStringLiteral("counts")).toObject().value(QStringLiteral("/odomice/pose")).toInt(), truth.rows);
    QCOMPARE(p.value(QStringLiteral("counts")).toObject().value(QStringLiteral("/odomice/pose")).toInt(), truth.rows);
    QCOMPARE(p.value(QStringLiteral("status")).toArray().size(), 0);

    // client.js sendAbuse(): 11 messages, each answered once, in order.
    struct Expected {
      int level;
      const char* text;
    };
    const Expected expected[] = {
        {2, "not valid JSON"},
        {2, "expected a JSON object"},
        {2, "subscribe: expected \"subscriptions\""},
        {2, "subscriptions[0].id: expected an integer"},
        {1, "unknown op 'noSuchOp'"},
        {1, "channel 12345 is not advertised"},
        {1, "no subscription with id 777"},
        {2, "exceeds the limit of 65536 bytes"},
        {2, "advertise is not supported: this server is subscribe-only"},
        {2, "clientMessageData is not supported"},
        {2, "setParameters is not supported"},
    };
    const QJsonArray status = a.value(QStringLiteral("status")).toArray();
    QCOMPARE(status.size(), static_cast<qsizetype>(std::size(expected)));
    for (qsizetype i = 0; i < status.size(); ++i) {
      const QJsonObject st = status.at(i).toObject();
      const QString message = st.value(QStringLiteral("message")).toString();
      QVERIFY2(message.contains(QString::fromUtf8(expected[i].text)),
               qPrintable(QStringLiteral("status %1: %2").arg(i).arg(message)));
      QCOMPARE(st.value(QStringLiteral("level")).toInt(), expected[i].level);
    }
  }

  void port_in_use_and_bad_listen() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    QVERIFY(fd >= 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    QCOMPARE(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    QCOMPARE(::listen(fd, 1), 0);
    socklen_t len = sizeof addr;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
    const QString where = QStringLiteral("127.0.0.1:%1").arg(ntohs(addr.sin_port));
    Run busy = run_cli({QStringLiteral("serve"), QStringLiteral("--params"), params_, QStringLiteral("--listen"), where,
                        path("forward.yaml")});
    ::close(fd);
    QCOMPARE(busy.exit_code, 1);
    QVERIFY2(busy.err.startsWith(QStringLiteral("odomice: ") + where + QStringLiteral(": cannot listen: ")) &&
                 busy.err.contains(QStringLiteral("in use")) && busy.err.count(QLatin1Char('\n')) == 1,
             qPrintable(busy.err));

    Run bad = run_cli({QStringLiteral("serve"), QStringLiteral("--params"), params_, QStringLiteral("--listen"),
                       QStringLiteral("robot.local:8765"), path("forward.yaml")});
    QCOMPARE(bad.exit_code, 2);
    QVERIFY2(bad.err.contains(QStringLiteral("robot.local:8765: not an IP address")), qPrintable(bad.err));
    Run port = run_cli({QStringLiteral("serve"), QStringLiteral("--params"), params_, QStringLiteral("--listen"),
                        QStringLiteral("127.0.0.1:70000"), path("forward.yaml")});
    QCOMPARE(port.exit_code, 2);
    QVERIFY2(port.err.contains(QStringLiteral("port must be 0-65535")), qPrintable(port.err));
  }

  // Without --exit-at-end the server keeps serving after the replay; SIGTERM
  // stops it cleanly (exit 0, the client summary printed).
  void sigterm_stops_cleanly() {
    Server server;
    QString why;
    QVERIFY2(server.start({QStringLiteral("--params"), params_, QStringLiteral("--speed"), QStringLiteral("0"),
                           path("forward.yaml")},
                          &why),
             qPrintable(why));
    QByteArray err;
    QDeadlineTimer deadline(20000);
    while (!err.contains("still serving") && !deadline.hasExpired()) {
      server.process->waitForReadyRead(100);
      err += server.process->readAllStandardError();
    }
    QVERIFY2(err.contains("still serving"), err.constData());
    RawWsClient late;  // a viewer that joins after the replay still gets the session
    std::string error;
    QVERIFY2(late.connect_and_handshake(server.port, 0, &error), error.c_str());
    RawWsClient::Frame frame;
    QVERIFY(late.read_frame(frame, 5000));
    QVERIFY(QByteArray::fromStdString(frame.payload).contains("\"serverInfo\""));
    // At most 32 viewers at once (ServerOptions::max_clients): the 33rd is refused.
    std::vector<std::unique_ptr<RawWsClient>> crowd;
    for (int i = 0; i < 31; ++i) {
      crowd.push_back(std::make_unique<RawWsClient>());
      QVERIFY2(crowd.back()->connect_and_handshake(server.port, 0, &error), error.c_str());
    }
    RawWsClient one_too_many;
    QVERIFY(!one_too_many.connect_and_handshake(server.port, 0, &error));
    QVERIFY2(error.find("503") != std::string::npos, error.c_str());
    server.process->terminate();
    QCOMPARE(server.finish(5000), 0);
    QVERIFY2((QString::fromUtf8(err) + server.err).contains(QStringLiteral("client 1 (")), qPrintable(server.err));
  }
};

QTEST_GUILESS_MAIN(TestRemoteServe)
#include "tst_remote_serve.moc"
