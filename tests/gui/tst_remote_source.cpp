// "Connect to robot…": odomice-gui tracking a robot's Foxglove WebSocket
// stream (ui/remote_source.*). A QWebSocketServer on its own thread plays a
// tiny scripted Foxglove server (serverInfo, advertise, then /odomice/frames
// message data of a simulated recording, batched by 10 ms of stream time as
// `odomice serve` does, far faster than real time); the truth is the CLI's
// own tracking loop on that recording.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QWebSocket>
#include <QWebSocketServer>

#include <atomic>
#include <cmath>

#include "../../core/src/interop/foxglove_json.hpp"
#include "gui_test_support.hpp"
#include "exporters.hpp"
#include "main_window.hpp"
#include "path_view.hpp"
#include "remote_source.hpp"
#include "tracking_session.hpp"

using namespace odomice;
using namespace odomice::ui;
using namespace odomice::gui_test;

namespace {

// The recording as RawFrames batches: one per 10 ms of stream time.
struct Batch {
  std::uint64_t t_ns;
  QByteArray json;
};
std::vector<Batch> batches_of(const std::string& recording) {
  std::vector<Batch> out;
  auto source = open_recording(recording);
  if (!source) return out;
  const auto devices = (*source)->devices();
  std::vector<Frame> batch;
  const auto flush = [&] {
    if (batch.empty()) return;
    std::string json;
    const std::uint64_t t_ns = foxglove::us_to_ns(batch.back().t_us);
    foxglove::append_raw_frames(json, t_ns, devices, batch);
    out.push_back({t_ns, QByteArray::fromStdString(json)});
    batch.clear();
  };
  (void)for_each_frame(**source, [&](const Frame& f) {
    if (!batch.empty() && f.t_us >= batch.front().t_us + 10000) flush();
    batch.push_back(f);
  });
  flush();
  return out;
}

// A scripted Foxglove server: serverInfo + advertise on connect; after a
// subscribe to /odomice/frames it sends batches [next, stop_at) in bursts.
class ScriptedServer : public QObject {
 public:
  ScriptedServer(std::vector<Batch> batches) : batches_(std::move(batches)) {}

  // All on the server's thread (invoked through queued calls).
  bool listen(quint16 port) {
    server_ = std::make_unique<QWebSocketServer>(QStringLiteral("scripted"), QWebSocketServer::NonSecureMode);
    server_->setSupportedSubprotocols({QStringLiteral("foxglove.websocket.v1")});
    if (!server_->listen(QHostAddress::LocalHost, port)) return false;
    port_ = server_->serverPort();
    connect(server_.get(), &QWebSocketServer::newConnection, this, [this] { accept(); });
    return true;
  }
  // Drops the connection and stops listening: the network went away.
  void drop() {
    timer_.stop();
    if (client_) client_->abort();
    client_ = nullptr;
    server_.reset();
  }
  void setRange(std::size_t next, std::size_t stop_at) {
    next_ = next;
    stop_at_ = stop_at;
  }

  quint16 port_ = 0;
  std::atomic<std::size_t> sent{0};  // index one past the last batch sent
  std::atomic<int> subscriptions{0};

 private:
  void accept() {
    client_ = server_->nextPendingConnection();
    client_->setParent(this);
    client_->sendTextMessage(QStringLiteral(
        R"({"op":"serverInfo","name":"odomice","capabilities":[],"supportedEncodings":[],"metadata":{},"sessionId":"1"})"));
    client_->sendTextMessage(QStringLiteral(
        R"({"op":"advertise","channels":[{"id":1,"topic":"/odomice/pose","encoding":"json","schemaName":"foxglove.PoseInFrame","schema":"{}","schemaEncoding":"jsonschema"},)"
        R"({"id":4,"topic":"/odomice/frames","encoding":"json","schemaName":"odomice.RawFrames","schema":"{}","schemaEncoding":"jsonschema"}]})"));
    QWebSocket* c = client_;
    connect(c, &QWebSocket::textMessageReceived, this, [this, c](const QString& text) {
      const QJsonObject m = QJsonDocument::fromJson(text.toUtf8()).object();
      if (m[QStringLiteral("op")].toString() != QStringLiteral("subscribe")) return;
      const QJsonObject s = m[QStringLiteral("subscriptions")].toArray().at(0).toObject();
      if (s[QStringLiteral("channelId")].toInt() != 4) return;
      sub_id_ = quint32(s[QStringLiteral("id")].toInteger());
      ++subscriptions;
      timer_.disconnect();
      connect(&timer_, &QTimer::timeout, this, [this, c] { burst(c); });
      timer_.start(1);
    });
  }
  void burst(QWebSocket* c) {
    // 20 batches (0.2 s of stream time) per millisecond-ish tick.
    for (int k = 0; k < 20 && next_ < stop_at_; ++k, ++next_) {
      const Batch& b = batches_[next_];
      QByteArray msg(13, '\0');
      msg[0] = 0x01;
      for (int i = 0; i < 4; ++i) msg[1 + i] = char((sub_id_ >> (8 * i)) & 0xFF);
      for (int i = 0; i < 8; ++i) msg[5 + i] = char((b.t_ns >> (8 * i)) & 0xFF);
      c->sendBinaryMessage(msg + b.json);
      sent = next_ + 1;
    }
    if (next_ >= stop_at_) timer_.stop();
  }

  std::vector<Batch> batches_;
  std::unique_ptr<QWebSocketServer> server_;
  QWebSocket* client_ = nullptr;
  QTimer timer_{this};
  quint32 sub_id_ = 0;
  std::size_t next_ = 0, stop_at_ = 0;
};

// The CLI loop's steps (t_s, pose), to compare with the window's history.
std::vector<TimedPose> cli_steps(const std::string& recording, const std::string& calibration) {
  std::vector<TimedPose> steps;
  auto cal = load_calibration(calibration);
  auto source = open_recording(recording);
  if (!cal || !source) return steps;
  auto map = match_devices(*cal, (*source)->devices());
  if (!map) return steps;
  Estimator estimator(cal->mice, *map, {});
  const StepCallback on_step = [&](const Step& s) { steps.push_back({s.t_s, s.pose}); };
  (void)for_each_frame(**source, [&](const Frame& f) { estimator.push(f, on_step); });
  estimator.finish(on_step);
  return steps;
}

template <class F>
void on_thread(QObject* o, F&& f) {
  QMetaObject::invokeMethod(o, std::forward<F>(f), Qt::BlockingQueuedConnection);
}

// The scripted server on its own thread (RemoteSource::connect blocks the
// test's thread until the first frames come); stopped however a test ends.
struct ServerThread {
  explicit ServerThread(std::vector<Batch> batches) : server(std::move(batches)) {
    server.moveToThread(&thread);
    thread.start();
  }
  ~ServerThread() {
    on_thread(&server, [this] { server.drop(); });
    thread.quit();
    thread.wait();
  }
  QThread thread;
  ScriptedServer server;
};

}  // namespace

class TestRemoteSource : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString cal_, rec_;
  std::vector<Batch> batches_;
  std::vector<TimedPose> truth_;

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName(QStringLiteral("odomice-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_remote_source"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("settings")));
    cal_ = dir_.filePath(QStringLiteral("cal.json"));
    QVERIFY(save_calibration(calibration_of(default_simulated_robot()), cal_.toStdString()).ok());
    rec_ = dir_.filePath(QStringLiteral("square.yaml"));
    QVERIFY(write_simulated_recording(rec_.toStdString(), Scenario::square, 11));
    batches_ = batches_of(rec_.toStdString());
    QVERIFY2(batches_.size() > 1000, "the square should drive for more than 10 s");
    truth_ = cli_steps(rec_.toStdString(), cal_.toStdString());
    QVERIFY(truth_.size() > 1000);
  }

  void final_pose_equals_odomice_track() {
    ServerThread st(batches_);
    ScriptedServer& server = st.server;
    bool listening = false;
    on_thread(&server, [&] {
      listening = server.listen(0);
      server.setRange(0, batches_.size());
    });
    QVERIFY(listening);

    TrackingSession session;
    MainWindow window(&session);
    SourceSpec spec;
    spec.kind = SourceKind::remote;
    spec.remote_address = "127.0.0.1:" + std::to_string(server.port_);
    spec.calibration_path = cal_.toStdString();
    QVERIFY(window.openSource(spec));
    QTRY_VERIFY_WITH_TIMEOUT(server.sent == batches_.size(), 30000);
    // The last steps stay open until later frames (or the local clock)
    // close them: every step but the last two or three arrives.
    QTRY_VERIFY_WITH_TIMEOUT(session.history().size() + 3 >= truth_.size(), 30000);
    const auto& h = session.history();
    QVERIFY(h.size() <= truth_.size());

    // Same frames, same estimator: the window's history starts with the
    // start pose (row 0), then row k + 1 is step k of the CLI, re-timed by
    // RemoteSource's constant offset onto the local clock. The count
    // spreading works on absolute times, so the offset could change the last
    // bits; 1 nm / 1 nrad is far above that rounding and far below any real
    // disagreement (one lost 10 ms batch moves the pose by ~0.1 mm).
    QCOMPARE(h.t_s().size(), h.size());
    const double offset_s = h.t_s()[1] - truth_.front().t_s;
    for (std::size_t i = 1; i < h.size(); ++i)
      QVERIFY2(std::abs(h.t_s()[i] - offset_s - truth_[i - 1].t_s) < 2e-6,
               qPrintable(QStringLiteral("step %1 at %2 vs %3").arg(i).arg(h.t_s()[i] - offset_s).arg(truth_[i - 1].t_s)));
    const std::size_t k = h.size() - 2;
    const Pose2 got = h.pose(), want = truth_[k].pose;
    QVERIFY2(std::abs(got.x_m - want.x_m) < 1e-9 && std::abs(got.y_m - want.y_m) < 1e-9 &&
                 std::abs(got.phi_rad - want.phi_rad) < 1e-9,
             qPrintable(pose_text(got) + QStringLiteral(" vs ") + pose_text(want)));
    // ...and the CLI's final pose is within the last open steps of it (the
    // square ends at rest: the last 3 steps move < 1 mm).
    QVERIFY(std::hypot(truth_.back().pose.x_m - want.x_m, truth_.back().pose.y_m - want.y_m) < 1e-3);

    QVERIFY(window.liveLabel()->text().startsWith(QStringLiteral("streaming from 127.0.0.1:")));
    QCOMPARE(window.pathView()->gapMarkCount(), std::size_t{0});
    session.close();
  }

  void reconnects_after_a_drop_and_shows_the_gap() {
    ServerThread st(batches_);
    ScriptedServer& server = st.server;
    const std::size_t half = batches_.size() / 2, resume = half + 100;  // 1 s of frames lost
    bool listening = false;
    on_thread(&server, [&] {
      listening = server.listen(0);
      server.setRange(0, half);
    });
    QVERIFY(listening);
    const quint16 port = server.port_;

    TrackingSession session;
    MainWindow window(&session);
    SourceSpec spec;
    spec.kind = SourceKind::remote;
    spec.remote_address = "127.0.0.1:" + std::to_string(port);
    spec.calibration_path = cal_.toStdString();
    QVERIFY(window.openSource(spec));
    QTRY_VERIFY_WITH_TIMEOUT(server.sent == half, 30000);
    QTRY_VERIFY_WITH_TIMEOUT(session.history().size() + 3 >= std::size_t(half), 30000);
    const std::size_t before = session.history().size();

    // The network goes away: the window says so and marks the gap.
    on_thread(&server, [&] { server.drop(); });
    QTRY_VERIFY2_WITH_TIMEOUT(window.liveLabel()->text().contains(QStringLiteral("reconnecting in")),
                              qPrintable(window.liveLabel()->text()), 10000);
    QTRY_COMPARE_WITH_TIMEOUT(window.pathView()->gapMarkCount(), std::size_t{1}, 10000);
    QVERIFY(window.liveLabel()->text().contains(QStringLiteral("gaps: 1")));

    // The server comes back on the same port; the robot drove on meanwhile.
    on_thread(&server, [&] {
      listening = server.listen(port);
      server.setRange(resume, batches_.size());
    });
    QVERIFY(listening);
    QTRY_VERIFY_WITH_TIMEOUT(server.sent == batches_.size(), 30000);
    QCOMPARE(server.subscriptions.load(), 2);
    // Tracking goes on from where it was: all later steps arrive (the lost
    // second is one step in the window's grid: its motion is missing).
    const std::size_t expected = truth_.size() - (resume - half);
    QTRY_VERIFY_WITH_TIMEOUT(session.history().size() + 3 >= expected, 30000);
    QVERIFY2(session.history().size() > before + 1000, qPrintable(QString::number(session.history().size())));
    QTRY_VERIFY_WITH_TIMEOUT(window.liveLabel()->text().startsWith(QStringLiteral("streaming from")), 10000);
    QCOMPARE(window.pathView()->gapMarkCount(), std::size_t{1});
    session.close();
  }

  void export_run_as_mcap_is_the_cli_export() {
    // File → Export run as MCAP… on a finished recording writes the same
    // bytes as `odomice track --params CAL REC -o RUN.mcap` (same run, same
    // writer); a remote source cannot be re-run and says so.
    TrackingSession session;
    MainWindow window(&session);
    SourceSpec spec;
    spec.kind = SourceKind::recording;
    spec.recording_path = rec_.toStdString();
    spec.calibration_path = cal_.toStdString();
    session.setSpeed(0.0);  // as fast as possible
    QVERIFY(window.openSource(spec));
    QTRY_VERIFY_WITH_TIMEOUT(session.isFinished(), 60000);
    const QString gui = dir_.filePath(QStringLiteral("gui.mcap")), cli = dir_.filePath(QStringLiteral("cli.mcap"));
    QVERIFY(window.exportMcapTo(gui));
    QProcess p;
    p.start(QStringLiteral(ODOMICE_CLI), {QStringLiteral("track"), QStringLiteral("--params"), cal_, rec_,
                                          QStringLiteral("-o"), cli});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 0);
    QFile a(gui), b(cli);
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    const QByteArray ga = a.readAll(), cb = b.readAll();
    QVERIFY(ga.size() > 1000000);
    QVERIFY2(ga == cb, qPrintable(QStringLiteral("%1 vs %2 bytes").arg(ga.size()).arg(cb.size())));
    spec.kind = SourceKind::remote;
    const Status st = export_run_mcap(spec, -1.0, dir_.filePath(QStringLiteral("remote.mcap")));
    QVERIFY(!st.ok());
    QVERIFY2(st.error().message.find("record the robot first") != std::string::npos, st.error().message.c_str());
  }

  void no_server_is_a_clear_error() {
    // Nothing listens on this port (bound then closed): connect() gives up
    // after its wait with an error naming the address.
    quint16 port = 0;
    {
      QWebSocketServer s(QStringLiteral("probe"), QWebSocketServer::NonSecureMode);
      QVERIFY(s.listen(QHostAddress::LocalHost, 0));
      port = s.serverPort();
    }
    const std::string address = "127.0.0.1:" + std::to_string(port);
    auto r = RemoteSource::connect(address, std::chrono::milliseconds(700));
    QVERIFY(!r.ok());
    QVERIFY2(r.error().message.starts_with(address + ": no odomice frames"), r.error().message.c_str());
    auto bad = RemoteSource::connect("no-port-here", std::chrono::milliseconds(100));
    QVERIFY(!bad.ok());
    QCOMPARE(bad.error().code, Errc::invalid_argument);
  }
};

QTEST_MAIN(TestRemoteSource)
#include "tst_remote_source.moc"
