// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 16 point 3: the mice table never shows stale values as current. A
// mouse silent for more than 0.5 s while the source runs reads "no data"
// (grey, 0 Hz); a paused source or a replay at its end greys every row, its
// tooltip says why and the line above the table says it in words.
//
// Truth: the simulator's scenario (when the mice move and when they stand
// still) and the session's own state (paused, finished).
#include <QApplication>
#include <QBrush>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <chrono>
#include <thread>

#include "gui_test_support.hpp"
#include "main_window.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/mouse_model.hpp"
#include "tracking_session.hpp"
#include "views/mice_table_model.hpp"
#include "views/replay_bar.hpp"

using namespace odomice;
using namespace odomice::ui;

namespace {

using M = MiceTableModel;

QString cell(const M* m, int row, int column, int role = Qt::DisplayRole) {
  return m->data(m->index(row, column), role).toString();
}
double rate_hz(const M* m, int row) { return cell(m, row, M::Rate).chopped(3).toDouble(); }  // "125 Hz"
bool grey(const M* m, int row) { return m->data(m->index(row, 0), M::NoDataRole).toBool(); }
QColor text_colour(const M* m, int row, int column) {
  return m->data(m->index(row, column), Qt::ForegroundRole).value<QBrush>().color();
}

// Every row greyed at 0 Hz, the tooltip's first line starting with `why`.
void all_rows_greyed(const M* m, const QString& why) {
  QVERIFY(m->rowCount() == 4);
  for (int r = 0; r < m->rowCount(); ++r) {
    QVERIFY2(grey(m, r), qPrintable(QString::number(r)));
    QCOMPARE(cell(m, r, M::Rate), QStringLiteral("0 Hz"));
    QCOMPARE(text_colour(m, r, M::Status), QColor(150, 150, 150));
    const QString tip = cell(m, r, M::Status, Qt::ToolTipRole);
    QVERIFY2(tip.startsWith(why), qPrintable(tip));
  }
}

// Live mice that pushed the robot 0.55 m (the simulator's frames, handed
// over as read) and then stand still: nothing more, and never an end.
class PushThenStill final : public Source {
 public:
  PushThenStill() {
    SimulationOptions o;
    o.scenario = Scenario::forward;
    inner_ = make_simulator(default_simulated_robot(), o);
  }
  std::vector<DeviceInfo> devices() const override { return inner_->devices(); }
  Result<std::size_t> read(std::span<Frame> out) override {
    if (inner_->at_end()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));  // as a live reader's timeout
      return std::size_t{0};
    }
    return inner_->read(out.first(std::min<std::size_t>(out.size(), 64)));
  }
  bool at_end() const override { return false; }
  std::string description() const override { return "live mice (fake)"; }

 private:
  std::unique_ptr<Source> inner_;
};

}  // namespace

class TestMiceTableFreshness : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  // The simulator's arcs at 1×: rows current; Pause (the replay bar's
  // button): grey, 0 Hz, "Paused"; Play: current again.
  void paused_source_greys_the_table() {
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    session.setSpeed(1.0);
    QVERIFY(window.openSource(SourceSpec{}));
    const M* m = window.miceModel();
    QTRY_VERIFY_WITH_TIMEOUT(rate_hz(m, 0) > 50, 5000);  // reporting (125–1000 Hz mice)
    for (int r = 0; r < m->rowCount(); ++r) QVERIFY2(!grey(m, r), qPrintable(cell(m, r, M::Status, Qt::ToolTipRole)));
    QVERIFY(!window.feedLine()->isVisible());

    QTest::mouseClick(window.replayBar()->playButton(), Qt::LeftButton);
    QVERIFY(session.isPaused());
    QTRY_VERIFY(window.feedLine()->isVisible());
    QVERIFY2(window.feedLine()->text().startsWith(QStringLiteral("Paused: the mice's values are those at t = ")),
             qPrintable(window.feedLine()->text()));
    all_rows_greyed(m, QStringLiteral("Paused: values at t = "));

    QTest::mouseClick(window.replayBar()->playButton(), Qt::LeftButton);
    QTRY_VERIFY(!window.feedLine()->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(rate_hz(m, 0) > 50, 5000);
    QVERIFY(!grey(m, 0));
  }

  // Live mice (stood in for by the simulator's 0.55 m push, then nothing:
  // a robot that stopped): once they have been silent for 0.5 s every row
  // reads "no data", 0 Hz, grey — not the state the estimator still holds.
  void no_data_for_silent_live_mice() {
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    OpenedSource opened;
    opened.source = std::make_unique<PushThenStill>();
    const Calibration cal = calibration_of(default_simulated_robot());
    opened.mice = cal.mice;
    auto map = match_devices(cal, opened.source->devices());
    QVERIFY(map.ok());
    opened.device_to_mouse = *map;
    opened.description = "live mice (fake)";
    opened.real_time = true;
    SourceSpec spec;
    spec.kind = SourceKind::live;
    session.open(std::move(opened), spec);
    const M* m = window.miceModel();
    QTRY_VERIFY(session.framesRead() > 0);
    for (int r = 0; r < 4; ++r) {
      QTRY_COMPARE_WITH_TIMEOUT(cell(m, r, M::Status), QStringLiteral("no data"), 5000);
      // The estimator's last word (ok, or an outlier at the push's end) is kept, not shown as current.
      const auto held = MouseHealth(m->data(m->index(r, M::Status), M::HealthRole).toInt());
      QVERIFY2(held != MouseHealth::silent && held != MouseHealth::removed && held != MouseHealth::saturated,
               qPrintable(MiceTableModel::health_label(held)));
      QCOMPARE(cell(m, r, M::Rate), QStringLiteral("0 Hz"));
      QVERIFY(grey(m, r));
      QCOMPARE(text_colour(m, r, M::Status), QColor(150, 150, 150));
      const QString tip = cell(m, r, M::Status, Qt::ToolTipRole);
      QVERIFY2(tip.startsWith(QStringLiteral("No data: no report for ")), qPrintable(tip));
    }
    QCOMPARE(session.feedState(), FeedState::running);
    QVERIFY(!window.feedLine()->isVisible());  // the source is fine: only the mice are still
  }

  // A short recording (the CLI's `odomice simulate`) played to its end flat
  // out: greyed with "Replay ended".
  void recording_to_its_end() {
    const std::string rec = dir_.filePath(QStringLiteral("square.yaml")).toStdString();
    QVERIFY(gui_test::write_simulated_recording(rec, Scenario::square, 5));
    const std::string cal = dir_.filePath(QStringLiteral("cal.json")).toStdString();
    QVERIFY(save_calibration(calibration_of(default_simulated_robot()), cal).ok());
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    session.setSpeed(0.0);
    QSignalSpy finished(&session, &TrackingSession::finished);
    SourceSpec spec;
    spec.kind = SourceKind::recording;
    spec.recording_path = rec;
    spec.calibration_path = cal;
    QVERIFY(window.openSource(spec));
    QVERIFY(finished.wait(60000));
    QCOMPARE(session.feedState(), FeedState::ended);
    QTRY_VERIFY(window.feedLine()->isVisible());
    QVERIFY2(window.feedLine()->text().startsWith(QStringLiteral("Replay ended: the mice's values are the last ones, at t = ")),
             qPrintable(window.feedLine()->text()));
    all_rows_greyed(window.miceModel(), QStringLiteral("Replay ended: values at t = "));
  }
};

QTEST_MAIN(TestMiceTableFreshness)
#include "tst_mice_table_freshness.moc"
