// SPDX-License-Identifier: GPL-3.0-or-later
// "Connect to robot…" end to end against the real `odomice serve` (not a
// scripted server): the CLI replays a simulated recording over the Foxglove
// WebSocket protocol on loopback, odomice-gui connects through its dialog,
// and the truth is `odomice track` on the same recording.
//  - final_pose_equals_track: every frame arrives, the window's final pose is
//    the CLI's.
//  - reconnects_after_serve_is_killed: SIGKILL mid-run, the window says so and
//    marks the gap, retries with backoff (0.25, 0.5, 1 s, …), picks up a
//    restarted server and tracks on from the pose it had; no thread is left
//    behind.
#include <QAction>
#include <QDialogButtonBox>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <time.h>

#include <cmath>
#include <memory>

#include "app_settings.hpp"
#include "dialogs/connect_dialog.hpp"
#include "gui_test_support.hpp"
#include "main_window.hpp"
#include "pose_algebra.hpp"
#include "process_run.hpp"
#include "remote/remote_source.hpp"
#include "tracking_session.hpp"
#include "views/path_view.hpp"

using namespace odomice;
using odomice::test::compose;
using namespace odomice::ui;
using namespace odomice::gui_test;

namespace {

QString resource(const char* rel) { return QStringLiteral(ODOMICE_RESOURCES_DIR "/") + QString::fromLatin1(rel); }

double monotonic_now_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

// Every thread of this process (QThreads and std::threads alike).
int thread_count() { return int(QDir(QStringLiteral("/proc/self/task")).entryList(QDir::Dirs | QDir::NoDotAndDotDot).size()); }

// The names of this process's threads (Linux comm: a QThread's objectName,
// else the program's name), for a failure message: which thread outlived
// its run.
QString thread_names() {
  QStringList names;
  const QDir tasks(QStringLiteral("/proc/self/task"));
  for (const QString& tid : tasks.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
    QFile comm(tasks.filePath(tid + QStringLiteral("/comm")));
    names << (comm.open(QIODevice::ReadOnly) ? QString::fromUtf8(comm.readAll()).trimmed() : tid);
  }
  return names.join(QStringLiteral(", "));
}

using Run = odomice::test::TextRun;

// `odomice ARGS`, killed after 60 s.
Run run_cli(const QStringList& args) {
  return odomice::test::as_text(odomice::test::run_process(QStringLiteral(ODOMICE_CLI), args, 60000));
}

// `odomice track --params CAL REC`: first and last CSV rows.
struct Track {
  int rows = 0;
  double first_t_s = NAN, last_t_s = NAN;
  Pose2 last{NAN, NAN, NAN};
};
Track track(const QString& cal, const QString& rec) {
  const Run r = run_cli({QStringLiteral("track"), QStringLiteral("--params"), cal, rec});
  Track t;
  const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  if (r.exit_code != 0 || lines.size() < 3) return t;
  t.rows = int(lines.size()) - 1;
  const QStringList first = lines[1].split(QLatin1Char(',')), last = lines.back().split(QLatin1Char(','));
  t.first_t_s = first[0].toDouble();
  t.last_t_s = last[0].toDouble();
  t.last = {last[1].toDouble(), last[2].toDouble(), last[3].toDouble()};
  return t;
}

// `odomice info --json REC`: frames of all devices.
qint64 recording_frames(const QString& rec) {
  const Run r = run_cli({QStringLiteral("info"), QStringLiteral("--json"), rec});
  qint64 n = 0;
  for (const auto& d : QJsonDocument::fromJson(r.out.toUtf8()).object().value(QStringLiteral("devices")).toArray())
    n += d.toObject().value(QStringLiteral("frames")).toInteger();
  return r.exit_code == 0 ? n : -1;
}

// A running `odomice serve`; port 0 picks a free one (read from its first line).
struct Serve {
  std::unique_ptr<QProcess> process = std::make_unique<QProcess>();
  quint16 port = 0;
  QString err;  // stderr, after finished()

  bool start(quint16 listen_port, const QStringList& args, QString* why) {
    process->start(QStringLiteral(ODOMICE_CLI), QStringList{QStringLiteral("serve"), QStringLiteral("--listen"),
                                                            QStringLiteral("127.0.0.1:%1").arg(listen_port)} +
                                                    args);
    QByteArray out;
    QDeadlineTimer deadline(20000);
    while (!out.contains('\n') && !deadline.hasExpired() && process->state() != QProcess::NotRunning) {
      process->waitForReadyRead(100);
      out += process->readAllStandardOutput();
    }
    const auto m = QRegularExpression(QStringLiteral("ws://127\\.0\\.0\\.1:(\\d+) ")).match(QString::fromUtf8(out));
    if (!m.hasMatch()) {
      *why = QStringLiteral("no listening line: ") + QString::fromUtf8(out + process->readAllStandardError());
      return false;
    }
    port = quint16(m.captured(1).toUInt());
    return true;
  }
  bool running() const { return process->state() != QProcess::NotRunning; }
  int finished() {
    err = QString::fromUtf8(process->readAllStandardError());
    return process->exitStatus() == QProcess::NormalExit ? process->exitCode() : -1;
  }
  // "odomice: client 1 (...): S messages sent, D dropped" (-1: no such line).
  qint64 dropped_messages() const {
    const auto m = QRegularExpression(QStringLiteral("client 1 \\([^)]*\\): \\d+ messages sent, (\\d+) dropped")).match(err);
    return m.hasMatch() ? m.captured(1).toLongLong() : -1;
  }
  ~Serve() {
    if (running()) {
      process->kill();
      process->waitForFinished(5000);
    }
  }
};

RemoteStatus remote_status() { return RemoteSource::latest_status().value_or(RemoteStatus{}); }

}  // namespace

class TestRemoteServeGui : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  const QString cal_ = resource("mice/default.json");  // the simulator's true mice
  QString rec_a_, rec_b_;
  Track truth_a_, truth_b_;
  qint64 frames_a_ = 0, frames_b_ = 0;

  void simulate(const QString& out, const char* seed, const char* duration_s) {
    const Run r = run_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("arcs"),
                           QStringLiteral("--mice"), cal_, QStringLiteral("--seed"), QString::fromLatin1(seed),
                           QStringLiteral("--duration"), QString::fromLatin1(duration_s), QStringLiteral("-o"), out});
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QCoreApplication::setOrganizationName(QStringLiteral("odomice-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_remote_serve_gui"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("settings")));
    rec_a_ = dir_.filePath(QStringLiteral("arcs_a.yaml"));
    rec_b_ = dir_.filePath(QStringLiteral("arcs_b.yaml"));
    simulate(rec_a_, "7", "6");
    simulate(rec_b_, "8", "3");
    truth_a_ = track(cal_, rec_a_);
    truth_b_ = track(cal_, rec_b_);
    frames_a_ = recording_frames(rec_a_);
    frames_b_ = recording_frames(rec_b_);
    QVERIFY2(truth_a_.rows > 500 && truth_b_.rows > 250, qPrintable(QString::number(truth_a_.rows)));
    QVERIFY(frames_a_ > 1000 && frames_b_ > 500);
    // The arcs turn: a pose composed with the wrong heading would show.
    QVERIFY(std::abs(truth_a_.last.phi_rad) > 0.2 && std::hypot(truth_b_.last.x_m, truth_b_.last.y_m) > 0.2);
  }

  // File → Connect to robot… on `odomice serve --speed 2 --exit-at-end`:
  // the window receives every frame of the recording and ends on the CLI's
  // final pose.
  void final_pose_equals_track() {
    Serve serve;
    QString why;
    // Twice real time: every frame reaches the window ahead of its clock, so
    // RemoteSource keeps one constant offset and the window's estimator sees
    // the recording's frames exactly, spaced exactly (at 1x a frame that
    // comes > 100 ms late on a loaded machine would shift the later ones).
    QVERIFY2(serve.start(0, {QStringLiteral("--params"), cal_, QStringLiteral("--speed"), QStringLiteral("2"),
                             QStringLiteral("--exit-at-end"), QStringLiteral("--wait-for-subscribers"),
                             QStringLiteral("1"), rec_a_},
                         &why),
             qPrintable(why));

    AppSettings().setLastCalibration(cal_);
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    const int threads_before = thread_count();
    const QString address = QStringLiteral("127.0.0.1:%1").arg(serve.port);
    ModalAnswers answers({[&](QWidget* w) {
      auto* dialog = qobject_cast<ConnectDialog*>(w);
      QVERIFY2(dialog, w->metaObject()->className());
      auto cleanup = qScopeGuard([dialog] { if (dialog->isVisible()) dialog->reject(); });
      dialog->addressEdit()->setText(address);
      auto* connect = dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
      QVERIFY(connect->isEnabled());
      QTest::mouseClick(connect, Qt::LeftButton);
    }});
    auto* action = window.findChild<QAction*>(QStringLiteral("action_connect_robot"));
    QVERIFY(action);
    action->trigger();  // returns once the first frames came (RemoteSource::connect)
    QCOMPARE(answers.answered(), 1);
    QVERIFY2(session.isOpen(), qPrintable(window.statusBar()->currentMessage()));
    QCOMPARE(session.spec().kind, SourceKind::remote);
    QCOMPARE(session.spec().remote_address, address.toStdString());

    QTRY_VERIFY_WITH_TIMEOUT(!serve.running(), 30000);
    QCOMPARE(serve.finished(), 0);
    QCOMPARE(serve.dropped_messages(), 0);  // the server's queue dropped nothing
    // The replay ended: the server closed with "replay finished" (code
    // 1001) and the window says so instead of reconnecting; its run
    // finishes (the estimator closes the last steps).
    QTRY_VERIFY2_WITH_TIMEOUT(window.liveLabel()->text().startsWith(QStringLiteral("replay finished")),
                              qPrintable(window.liveLabel()->text()), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(session.isFinished(), 10000);
    const RemoteStatus st = remote_status();
    QCOMPARE(qint64(st.frames), frames_a_);
    QCOMPARE(st.dropped_frames, std::uint64_t{0});
    QCOMPARE(st.gaps, std::uint64_t{0});
    QVERIFY(st.ended);
    QCOMPARE(window.pathView()->gapMarkCount(), std::size_t{0});
    const auto& h = session.history();
    // Its time counts from the first frame: the last step is the
    // recording's span after it (within the idle steps closed meanwhile).
    QVERIFY(!h.t_s().empty());
    const double shown_s = h.t_s().back() - session.timeOriginS();
    QVERIFY2(shown_s >= truth_a_.last_t_s - truth_a_.first_t_s - 0.02 && shown_s < 30.0, qPrintable(QString::number(shown_s)));
    // Same frames, same spacing, same estimator: the poses agree to the
    // CSV's 9 significant digits (< 1e-8 over these few metres; the re-timed
    // absolute times change the last bits, ~1e-12). One lost 10 ms batch
    // would move the pose by ~1e-3 m.
    const Pose2 got = h.pose(), want = truth_a_.last;
    QVERIFY2(std::abs(got.x_m - want.x_m) < 1e-7 && std::abs(got.y_m - want.y_m) < 1e-7 &&
                 std::abs(got.phi_rad - want.phi_rad) < 1e-7,
             qPrintable(pose_text(got) + QStringLiteral(" vs odomice track ") + pose_text(want)));
    QVERIFY(h.size() >= std::size_t(truth_a_.rows));  // every step of the CLI (then still ones)

    session.close();
    QCOMPARE(RemoteSource::latest_status().has_value(), false);
    QTRY_VERIFY2_WITH_TIMEOUT(thread_count() == threads_before,
                              qPrintable(QStringLiteral("%1 threads, %2 before: %3")
                                             .arg(thread_count()).arg(threads_before).arg(thread_names())),
                              5000);
  }

  // SIGKILL of the server mid-run: the window shows the loss and a gap mark,
  // retries with backoff, and tracks on with a restarted server from the
  // pose it had when the stream broke.
  void reconnects_after_serve_is_killed() {
    Serve first;
    QString why;
    QVERIFY2(first.start(0, {QStringLiteral("--params"), cal_, QStringLiteral("--wait-for-subscribers"),
                             QStringLiteral("1"), rec_a_},
                         &why),
             qPrintable(why));
    const quint16 port = first.port;

    TrackingSession session;
    MainWindow window(&session);
    window.show();
    const int threads_before = thread_count();
    SourceSpec spec;
    spec.kind = SourceKind::remote;
    spec.remote_address = "127.0.0.1:" + std::to_string(port);
    spec.calibration_path = cal_.toStdString();
    QVERIFY(window.openSource(spec));
    const int threads_connected = thread_count();
    QVERIFY(threads_connected > threads_before);  // the client's and the acquisition threads

    // A third of the 6 s recording at real time, then the robot's process dies.
    QTRY_VERIFY_WITH_TIMEOUT(qint64(remote_status().frames) > frames_a_ / 3, 10000);
    QVERIFY2(window.liveLabel()->text().startsWith(QStringLiteral("streaming from")),
             qPrintable(window.liveLabel()->text()));
    QCOMPARE(window.pathView()->gapMarkCount(), std::size_t{0});
    first.process->kill();
    QVERIFY(first.process->waitForFinished(5000));
    const double t_kill_s = monotonic_now_s();

    QTRY_VERIFY2_WITH_TIMEOUT(window.liveLabel()->text().contains(QStringLiteral("reconnecting in 0.25 s")),
                              qPrintable(window.liveLabel()->text()), 5000);
    QTRY_COMPARE_WITH_TIMEOUT(window.pathView()->gapMarkCount(), std::size_t{1}, 5000);
    QVERIFY(window.liveLabel()->text().contains(QStringLiteral("gaps: 1")));
    const qint64 frames_before = qint64(remote_status().frames);
    QVERIFY(frames_before < frames_a_);  // killed mid-run
    // Nobody listens: the retries back off (0.25 s, 0.5 s, 1 s) on the same
    // threads.
    QTRY_VERIFY2_WITH_TIMEOUT(window.liveLabel()->text().contains(QStringLiteral("reconnecting in 1 s")),
                              qPrintable(window.liveLabel()->text()), 5000);
    QCOMPARE(thread_count(), threads_connected);
    QCOMPARE(qint64(remote_status().frames), frames_before);

    // The frames that came before the kill are all in closed steps once the
    // window's clock passed them (they were re-timed <= ~110 ms ahead of it).
    const auto& h = session.history();
    QTRY_VERIFY_WITH_TIMEOUT(h.t_s().back() > t_kill_s + 0.5, 5000);
    const Pose2 at_gap = h.pose();

    // The robot's server comes back on the same port and replays another
    // drive (its clock starts over, as a rebooted robot's would).
    Serve second;
    QVERIFY2(second.start(port, {QStringLiteral("--params"), cal_, QStringLiteral("--speed"), QStringLiteral("2"),
                                 QStringLiteral("--wait-for-subscribers"), QStringLiteral("1"), rec_b_},
                          &why),
             qPrintable(why));
    QTRY_VERIFY2_WITH_TIMEOUT(window.liveLabel()->text().startsWith(QStringLiteral("streaming from")),
                              qPrintable(window.liveLabel()->text()), 10000);
    const double t_resumed_s = monotonic_now_s();  // at or after its first frame arrived
    QTRY_COMPARE_WITH_TIMEOUT(qint64(remote_status().frames), frames_before + frames_b_, 20000);
    QCOMPARE(remote_status().gaps, std::uint64_t{1});
    QCOMPARE(window.pathView()->gapMarkCount(), std::size_t{1});
    const double last_frame_s = t_resumed_s + 0.1 + (truth_b_.last_t_s - truth_b_.first_t_s);
    QTRY_VERIFY_WITH_TIMEOUT(h.t_s().back() > last_frame_s + 0.03, 20000);

    // The second drive continues from the pose at the gap. Its steps lie on
    // the first connection's step grid, not on the grid `odomice track` cuts
    // it into, so the two differ by the twist fit's discretisation
    // (docs/design.md#the-papers-method: 0.1 mm over a 2.6 m drive at any
    // step length; 1.3 µm measured here). 0.1 mm / 0.1 mrad is that bound,
    // and far below a pose composed wrongly, a lost batch or a re-timing
    // that folded steps together.
    const Pose2 got = h.pose(), want = compose(at_gap, truth_b_.last);
    const double dphi_rad = std::remainder(got.phi_rad - want.phi_rad, 2 * M_PI);  // φ is not wrapped
    QVERIFY2(std::hypot(got.x_m - want.x_m, got.y_m - want.y_m) < 1e-4 && std::abs(dphi_rad) < 1e-4,
             qPrintable(pose_text(got) + QStringLiteral(" vs ") + pose_text(want)));

    session.close();
    QTRY_COMPARE_WITH_TIMEOUT(thread_count(), threads_before, 5000);
  }
};

QTEST_MAIN(TestRemoteServeGui)
#include "tst_remote_serve_gui.moc"
