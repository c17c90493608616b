// SPDX-License-Identifier: GPL-3.0-or-later
// "Connect to robot…": odomice-gui tracking a robot's Foxglove WebSocket
// stream (ui/remote/remote_source.*). A QWebSocketServer on its own thread plays a
// tiny scripted Foxglove server (serverInfo, advertise, then /odomice/frames
// message data of a simulated recording, batched by 10 ms of stream time as
// `odomice serve` does, far faster than real time); the truth is the CLI's
// own tracking loop on that recording.
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLocale>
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

#include "odomice/foxglove_json.hpp"
#include "gui_test_support.hpp"
#include "actions/exporters.hpp"
#include "main_window.hpp"
#include "views/mice_table_model.hpp"
#include "views/path_view.hpp"
#include "remote/remote_source.hpp"
#include "views/replay_bar.hpp"
#include "tracking_session.hpp"
#include "views/twist_plot.hpp"

using namespace odomice;
using namespace odomice::ui;
using namespace odomice::gui_test;

namespace {

// The recording as RawFrames batches: one per 10 ms of stream time.
struct Batch {
  std::uint64_t t_ns;
  QByteArray json;
  std::vector<Frame> frames;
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
    out.push_back({t_ns, QByteArray::fromStdString(json), batch});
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
// subscribe to /odomice/frames it sends batches [next, stop_at) in bursts,
// or paced at 1x (setPaced) with the batches from `hold_at` on held back
// `hold_ms` (a stalled network); after the last one it closes with
// `close_reason` when set (as `odomice serve --exit-at-end` does).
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
  void setPaced(std::size_t hold_at, double hold_ms) {
    paced_ = true;
    hold_at_ = hold_at;
    hold_ms_ = hold_ms;
  }
  void setCloseReason(const QString& reason) { close_reason_ = reason; }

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
      clock_.start();
      first_ = next_;
      timer_.start(1);
    });
  }
  // When batch i is due (paced): its stream time since the first one sent,
  // held ones not before the hold's start + hold_ms.
  double due_ms(std::size_t i) const {
    const auto since_ms = [this](std::size_t k) { return double(batches_[k].t_ns - batches_[first_].t_ns) * 1e-6; };
    return i >= hold_at_ ? std::max(since_ms(i), since_ms(hold_at_) + hold_ms_) : since_ms(i);
  }
  void burst(QWebSocket* c) {
    // Bursts: 20 batches (0.2 s of stream time) per millisecond-ish tick.
    for (int k = 0; (paced_ || k < 20) && next_ < stop_at_; ++k, ++next_) {
      if (paced_ && due_ms(next_) > double(clock_.nsecsElapsed()) * 1e-6) break;
      const Batch& b = batches_[next_];
      QByteArray msg(13, '\0');
      msg[0] = 0x01;
      for (int i = 0; i < 4; ++i) msg[1 + i] = char((sub_id_ >> (8 * i)) & 0xFF);
      for (int i = 0; i < 8; ++i) msg[5 + i] = char((b.t_ns >> (8 * i)) & 0xFF);
      c->sendBinaryMessage(msg + b.json);
      sent = next_ + 1;
    }
    if (next_ >= stop_at_) {
      timer_.stop();
      if (!close_reason_.isEmpty()) c->close(QWebSocketProtocol::CloseCodeGoingAway, close_reason_);
    }
  }

  std::vector<Batch> batches_;
  std::unique_ptr<QWebSocketServer> server_;
  QWebSocket* client_ = nullptr;
  QTimer timer_{this};
  quint32 sub_id_ = 0;
  std::size_t next_ = 0, stop_at_ = 0, first_ = 0;
  bool paced_ = false;
  std::size_t hold_at_ = SIZE_MAX;
  double hold_ms_ = 0.0;
  QElapsedTimer clock_;
  QString close_reason_;
};

// The CLI loop's steps (t_s, pose) on the frames `feed(source, push)`
// pushes, then finish(): what the window's history must equal.
template <class Feed>
std::vector<TimedPose> estimator_steps(const std::string& recording, const std::string& calibration, Feed&& feed) {
  std::vector<TimedPose> steps;
  auto cal = load_calibration(calibration);
  auto source = open_recording(recording);
  if (!cal || !source) return steps;
  auto map = match_devices(*cal, (*source)->devices());
  if (!map) return steps;
  Estimator estimator(cal->mice, *map, {});
  const StepCallback on_step = [&](const Step& s) { steps.push_back({s.t_s, s.pose}); };
  feed(**source, [&](const Frame& f) { estimator.push(f, on_step); });
  estimator.finish(on_step);
  return steps;
}

// ... on the whole recording.
std::vector<TimedPose> cli_steps(const std::string& recording, const std::string& calibration) {
  return estimator_steps(recording, calibration,
                         [](Source& source, const auto& push) { (void)for_each_frame(source, push); });
}

// ... on the frames of batches [from, n).
std::vector<TimedPose> steps_of(const std::vector<Batch>& batches, std::size_t from, std::size_t n,
                                const std::string& recording, const std::string& calibration) {
  return estimator_steps(recording, calibration, [&](Source&, const auto& push) {
    for (std::size_t b = from; b < n && b < batches.size(); ++b)
      for (const Frame& f : batches[b].frames) push(f);
  });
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

  // "Connect to robot…" on 127.0.0.1:PORT with the test's calibration.
  SourceSpec remote_spec(quint16 port) const {
    SourceSpec spec;
    spec.kind = SourceKind::remote;
    spec.remote_address = "127.0.0.1:" + std::to_string(port);
    spec.calibration_path = cal_.toStdString();
    return spec;
  }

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
    QVERIFY(window.openSource(remote_spec(server.port_)));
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
    QVERIFY(window.openSource(remote_spec(port)));
    QTRY_VERIFY_WITH_TIMEOUT(server.sent == half, 30000);
    QTRY_VERIFY_WITH_TIMEOUT(session.history().size() + 3 >= std::size_t(half), 30000);
    const std::size_t before = session.history().size();

    // The network goes away: the window says so and marks the gap.
    on_thread(&server, [&] { server.drop(); });
    QTRY_VERIFY2_WITH_TIMEOUT(window.liveLabel()->text().contains(QStringLiteral("reconnecting in")),
                              qPrintable(window.liveLabel()->text()), 10000);
    QTRY_COMPARE_WITH_TIMEOUT(window.pathView()->gapMarkCount(), std::size_t{1}, 10000);
    QVERIFY(window.liveLabel()->text().contains(QStringLiteral("gaps: 1")));
    // The mice table is greyed, 0 Hz, and the line above it says why (issue 16).
    QTRY_VERIFY2(window.feedLine()->text().startsWith(QStringLiteral("Connection lost: the mice's values are those at t = ")),
                 qPrintable(window.feedLine()->text()));
    QVERIFY(window.feedLine()->isVisibleTo(&window));
    for (int r = 0; r < window.miceModel()->rowCount(); ++r) {
      const QModelIndex rate = window.miceModel()->index(r, MiceTableModel::Rate);
      QVERIFY(window.miceModel()->data(rate, MiceTableModel::NoDataRole).toBool());
      QCOMPARE(window.miceModel()->data(rate).toString(), QStringLiteral("0 Hz"));
      QVERIFY2(window.miceModel()->tooltip(std::size_t(r)).startsWith(QStringLiteral("Connection lost: values at t = ")),
               qPrintable(window.miceModel()->tooltip(std::size_t(r))));
    }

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
    QTRY_VERIFY(!window.feedLine()->isVisibleTo(&window));
    session.close();
  }

  // `odomice serve --exit-at-end` closes with "replay finished" (1001) at
  // the end of its recording: the window says so, does not reconnect or
  // count a gap, and finishes the run (the estimator's last steps close:
  // the final pose is the CLI's on those frames). Its time axis counts from
  // the first frame, not from this machine's boot (CLOCK_MONOTONIC).
  void a_finished_replay_says_so_and_ends_the_run() {
    ServerThread st(batches_);
    ScriptedServer& server = st.server;
    constexpr std::size_t n = 300;  // 3 s of the square
    bool listening = false;
    on_thread(&server, [&] {
      listening = server.listen(0);
      server.setRange(0, n);
      server.setCloseReason(QStringLiteral("replay finished"));
    });
    QVERIFY(listening);

    TrackingSession session;
    MainWindow window(&session);
    QVERIFY(window.openSource(remote_spec(server.port_)));
    QTRY_VERIFY_WITH_TIMEOUT(session.isFinished(), 30000);
    QTRY_VERIFY2_WITH_TIMEOUT(window.liveLabel()->text().startsWith(QStringLiteral("replay finished")),
                              qPrintable(window.liveLabel()->text()), 5000);
    QTest::qWait(800);  // a reconnection would come 0.25 s after the close
    QCOMPARE(server.subscriptions.load(), 1);
    QVERIFY2(!window.liveLabel()->text().contains(QStringLiteral("reconnecting")),
             qPrintable(window.liveLabel()->text()));
    QVERIFY2(window.liveLabel()->text().contains(QStringLiteral("gaps: 0")), qPrintable(window.liveLabel()->text()));
    QCOMPARE(window.pathView()->gapMarkCount(), std::size_t{0});
    QTRY_VERIFY2(window.feedLine()->text().startsWith(QStringLiteral("Replay ended")), qPrintable(window.feedLine()->text()));

    const auto want = steps_of(batches_, 0, n, rec_.toStdString(), cal_.toStdString());
    QVERIFY(want.size() > 250);
    const Pose2 got = session.history().pose();
    QVERIFY2(std::abs(got.x_m - want.back().pose.x_m) < 1e-9 && std::abs(got.y_m - want.back().pose.y_m) < 1e-9 &&
                 std::abs(got.phi_rad - want.back().pose.phi_rad) < 1e-9,
             qPrintable(pose_text(got) + QStringLiteral(" vs ") + pose_text(want.back().pose)));

    // "t = 3.0 s": the frames' span (first to last frame, bursts keep one
    // offset), 0.05 s for the one decimal shown.
    const double span_s = double(batches_[n - 1].frames.back().t_us - batches_[0].frames.front().t_us) * 1e-6;
    QLabel* t_label = nullptr;
    for (QLabel* l : window.replayBar()->findChildren<QLabel*>())
      if (l->text().startsWith(QStringLiteral("t = "))) t_label = l;
    QVERIFY(t_label);
    window.replayBar()->refresh();
    const double shown_s = t_label->text().section(QLatin1Char(' '), 2, 2).toDouble();
    QVERIFY2(std::abs(shown_s - span_s) < 0.051, qPrintable(t_label->text() + QStringLiteral(" vs %1 s").arg(span_s)));
    // The twist plot's time ticks label the run's 0 .. 3 s too.
    window.twistPlot()->replot();
    const QVector<QString> ticks = window.twistPlot()->xAxis->tickVectorLabels();
    QVERIFY(ticks.size() >= 2);
    for (const QString& tick : ticks) {
      const double t_s = QLocale().toDouble(tick);
      QVERIFY2(t_s >= -1.0 && t_s <= span_s + 1.0, qPrintable(ticks.join(QLatin1Char(' '))));
    }
    session.close();
  }

  // At 1x a batch the network holds back 250 ms (beyond RemoteSource's
  // 100 ms margin) in the middle of motion: the frames keep the robot's
  // spacing (one offset for all), so an estimator on them gives the CLI's
  // steps. Raising the offset there shifted every later frame by 249.7 ms:
  // 25 still steps inserted (192 vs 167), a false stop in the speed plot
  // (the final pose only 2e-8 m off: the counts are all there).
  void a_late_frame_in_motion_keeps_the_robots_spacing() {
    // Batches [from, n) at 1x: held in motion, 1 s into it (the first batch
    // after which the CLI's path moves > 1 mm in 0.1 s, + 100), 1 s after
    // the first one sent; then 0.6 s more.
    const auto moving = [&](std::size_t b) {
      const double t_s = double(batches_[b].frames.front().t_us) * 1e-6;
      const auto at = std::lower_bound(truth_.begin(), truth_.end(), t_s,
                                       [](const TimedPose& p, double t) { return p.t_s < t; });
      return at - truth_.begin() > 5 && truth_.end() - at > 5 &&
             std::hypot((at + 5)->pose.x_m - (at - 5)->pose.x_m, (at + 5)->pose.y_m - (at - 5)->pose.y_m) > 1e-3;
    };
    std::size_t hold_at = 0;
    while (hold_at < batches_.size() && !moving(hold_at)) ++hold_at;
    hold_at += 100;
    QVERIFY(hold_at + 60 < batches_.size() && moving(hold_at));
    const std::size_t from = hold_at - 100, n = hold_at + 60;

    ServerThread st(batches_);
    ScriptedServer& server = st.server;
    bool listening = false;
    on_thread(&server, [&] {
      listening = server.listen(0);
      server.setRange(from, n);
      server.setPaced(hold_at, 250.0);
    });
    QVERIFY(listening);
    auto remote = RemoteSource::connect("127.0.0.1:" + std::to_string(server.port_));
    QVERIFY2(remote.ok(), remote.ok() ? "" : remote.error().message.c_str());
    std::vector<Frame> sent;
    for (std::size_t b = from; b < n; ++b) sent.insert(sent.end(), batches_[b].frames.begin(), batches_[b].frames.end());
    std::vector<Frame> got, buffer(4096);
    QElapsedTimer waited;
    waited.start();
    while (got.size() < sent.size() && waited.elapsed() < 20000) {
      auto k = (*remote)->read(buffer);
      QVERIFY(k.ok());
      got.insert(got.end(), buffer.begin(), buffer.begin() + long(*k));
    }
    QCOMPARE(got.size(), sent.size());
    const std::int64_t offset_us = got.front().t_us - sent.front().t_us;
    std::int64_t worst_us = 0;
    std::size_t worst_at = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
      if (std::abs(got[i].t_us - sent[i].t_us - offset_us) > worst_us) {
        worst_us = std::abs(got[i].t_us - sent[i].t_us - offset_us);
        worst_at = i;
      }

    // The estimator on the received frames, back on the robot's clock.
    auto cal = load_calibration(cal_.toStdString());
    QVERIFY(cal.ok());
    auto map = match_devices(*cal, (*remote)->devices());
    QVERIFY(map.ok());
    Estimator estimator(cal->mice, *map, {});
    std::vector<TimedPose> steps;
    const StepCallback on_step = [&](const Step& s) { steps.push_back({s.t_s, s.pose}); };
    for (const Frame& f : got) estimator.push(f, on_step);
    estimator.finish(on_step);
    const auto want = steps_of(batches_, from, n, rec_.toStdString(), cal_.toStdString());
    const Pose2 a = steps.back().pose, b = want.back().pose;
    const double error_m = std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
    // One offset: the same frames with the same spacing give the same steps
    // (1e-9: the absolute times change the last bits only).
    QVERIFY2(worst_us == 0 && steps.size() == want.size() && error_m < 1e-9,
             qPrintable(QStringLiteral("frame %1 re-timed %2 us off the first one's offset; %3 vs %4 steps; "
                                       "final pose %5 m off the CLI's")
                            .arg(worst_at).arg(worst_us).arg(steps.size()).arg(want.size()).arg(error_m)));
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
