// SPDX-License-Identifier: GPL-3.0-or-later
// Where the mice's health shows in the window (issue "Mice that fail the way
// real mice fail", item 5): the health timeline under the residual plot, the
// mice table's tooltip, the speed gauge and the coasting warning of the
// status line. A simulated faulty run (four-one-faulty.json: mouse 3 reads
// 20 % long) against a plain Estimator run of the same frames, and hand-made
// steps where a state must show that the simulation does not produce.
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <qcustomplot.h>

#include "gui_test_support.hpp"
#include "health_style.hpp"
#include "main_window.hpp"
#include "model/health_spans.hpp"
#include "model/source_opening.hpp"
#include "tracking_session.hpp"
#include "views/health_timeline.hpp"
#include "views/mice_table_model.hpp"
#include "views/speed_gauge.hpp"
#include "views/status_line.hpp"

using namespace odomice;
using namespace odomice::ui;

namespace {

SourceSpec faulty_spec() {
  SourceSpec spec;
  spec.simulator_mice_path = ODOMICE_RESOURCES_DIR "/mice/four-one-faulty.json";
  spec.simulation.duration_s = 0.0;  // the default ~2.5 m of arcs
  return spec;
}

// The estimator's steps of a plain run of `spec`.
std::vector<Step> plain_steps(const SourceSpec& spec) {
  std::vector<Step> steps;
  auto opened = open_source(spec);
  if (!opened.ok()) return steps;
  Estimator estimator(opened->mice, opened->device_to_mouse, spec.estimator);
  const StepCallback keep = [&](const Step& s) { steps.push_back(s); };
  if (!for_each_frame(*opened->source, [&](const Frame& f) { estimator.push(f, keep); }).ok()) return {};
  estimator.finish(keep);
  return steps;
}

// Two mice; per step (sensor speeds, health of mouse 1, coasted).
struct HandStep {
  double speed0_mps, speed1_mps;
  MouseHealth health1;
  bool coasted;
};
StepBatch hand_made(const std::vector<HandStep>& rows) {
  StepBatch b(2);
  for (std::size_t s = 0; s < rows.size(); ++s) {
    StepRow row;
    row.t_s = 1.0 + 0.01 * double(s + 1);
    row.duration_s = 0.01;
    row.coasted = rows[s].coasted;
    b.steps.push_back(row);
    for (std::size_t m = 0; m < 2; ++m) {
      b.residual_m.push_back(m == 1 ? 2e-4 : 1e-5);
      b.outlier.push_back(0);
      b.health.push_back(m == 1 ? rows[s].health1 : MouseHealth::ok);
      b.sensor_speed_mps.push_back(m == 0 ? rows[s].speed0_mps : rows[s].speed1_mps);
    }
  }
  return b;
}

std::vector<MouseModel> two_mice() {
  std::vector<MouseModel> mice(2);
  mice[0].device = {"usb-1", "Mouse A", "/dev/input/event4"};
  mice[1].device = {"usb-2", "Mouse B", "/dev/input/event5"};
  mice[1].position_m = {0.1, 0.0};
  mice[1].max_speed_mps = 1.0;  // mouse 0 keeps the default 0.7 m/s
  return mice;
}

}  // namespace

class TestHealthViews : public QObject {
  Q_OBJECT

 private slots:
  void timeline_spans_are_the_estimators_states() {
    TrackingSession session;
    MainWindow window(&session);
    session.setSpeed(0.0);
    QSignalSpy finished(&session, &TrackingSession::finished);
    QVERIFY(window.openSource(faulty_spec()));
    QVERIFY(finished.wait(60000));
    const std::vector<Step> ref = plain_steps(faulty_spec());
    QCOMPARE(session.history().size(), ref.size());

    // The same spans as the plain run's health, merged the same way.
    HealthSpans expected;
    expected.reset(4);
    for (const Step& s : ref)
      for (std::size_t i = 0; i < 4; ++i) expected.append(i, s.t_s, s.duration_s, s.health[i]);
    const HealthSpans& got = window.healthTimeline()->spans();
    QCOMPARE(got.mouse_count(), std::size_t(4));
    double time_in[4][7] = {};
    for (std::size_t i = 0; i < 4; ++i) {
      QCOMPARE(got.spans(i).size(), expected.spans(i).size());
      for (std::size_t k = 0; k < got.spans(i).size(); ++k) {
        const HealthSpan& a = got.spans(i)[k];
        const HealthSpan& b = expected.spans(i)[k];
        QVERIFY(a.health == b.health && a.start_s == b.start_s && a.end_s == b.end_s);
        time_in[i][int(a.health)] += a.end_s - a.start_s;
      }
    }
    // Mouse 3 is an outlier for most of the run; the healthy mice are ok,
    // in one span or a few: memory follows the changes of state.
    const double run_s = ref.back().t_s - (ref.front().t_s - ref.front().duration_s);
    qInfo("%zu steps, %zu spans; mouse 3 outlier %.1f s of %.1f s", ref.size(), got.span_count(),
          time_in[2][int(MouseHealth::outlier)], run_s);
    QVERIFY2(time_in[2][int(MouseHealth::outlier)] > 0.5 * run_s, qPrintable(QString::number(time_in[2][1])));
    for (int i : {0, 1, 3}) QVERIFY(time_in[i][int(MouseHealth::ok)] > 0.95 * run_s);
    QVERIFY2(got.span_count() < ref.size() / 10, qPrintable(QString::number(got.span_count())));

    // Hovering mouse 3's row in the middle of the run names it and its state.
    window.resize(1380, 860);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    HealthTimeline* timeline = window.healthTimeline();
    timeline->xAxis->setRange(ref.front().t_s, ref.back().t_s);
    timeline->replot();
    const double mid_t = 0.5 * (ref.front().t_s + ref.back().t_s);
    const HealthSpan* mid = got.at(2, mid_t);
    QVERIFY(mid);
    const QString hover = timeline->describeAt(QPointF(timeline->xAxis->coordToPixel(mid_t), timeline->yAxis->coordToPixel(2.0)));
    QVERIFY2(hover.startsWith(QStringLiteral("mouse 3 (odomice simulated mouse 3): ") + health_label(mid->health)),
             qPrintable(hover));
    QVERIFY2(hover.contains(health_reason(mid->health)), qPrintable(hover));

    // A seek back cuts the spans at the new stream time, like the other plots.
    session.setPaused(true);
    const double target = ref.front().t_s + 3.0;
    session.seek(target);
    QTRY_VERIFY_WITH_TIMEOUT(!session.history().t_s().empty() && session.history().t_s().back() <= target + 0.011 &&
                                 session.history().t_s().back() > target - 0.05,
                             20000);
    QTRY_VERIFY_WITH_TIMEOUT(timeline->spans().spans(0).size() > 0 &&
                                 timeline->spans().spans(0).back().end_s == session.history().t_s().back(),
                             5000);
    for (std::size_t i = 0; i < 4; ++i) QVERIFY(timeline->spans().spans(i).back().end_s <= target + 0.011);

    // Another source: its own rows, nothing left of this run.
    std::vector<MouseModel> mice = two_mice();
    session.showSteps(mice, hand_made({{0.1, 0.1, MouseHealth::silent, false}}));
    QCOMPARE(timeline->spans().mouse_count(), std::size_t(2));
    QCOMPARE(timeline->spans().spans(1).size(), std::size_t(1));
    QCOMPARE(timeline->spans().spans(1)[0].health, MouseHealth::silent);
  }

  void timeline_shows_each_lift_off() {
    // five-one-lifting.json: mouse 3 lifts off at random while the robot
    // drives. Every lift-off the simulator made (its ground truth) shows as
    // a "lifted" span of mouse 3's row overlapping it; the other rows show
    // (almost) none.
    SourceSpec spec;
    spec.simulator_mice_path = ODOMICE_RESOURCES_DIR "/mice/five-one-lifting.json";
    spec.simulation.duration_s = 0.0;
    auto robot = load_simulated_robot(spec.simulator_mice_path);
    QVERIFY2(robot, robot ? "" : robot.error().message.c_str());
    const std::vector<FaultInterval> faults = simulated_faults(*robot, spec.simulation);
    TrackingSession session;
    MainWindow window(&session);
    session.setSpeed(0.0);
    QSignalSpy finished(&session, &TrackingSession::finished);
    QVERIFY(window.openSource(spec));
    QVERIFY(finished.wait(60000));
    const HealthSpans& spans = window.healthTimeline()->spans();
    QCOMPARE(spans.mouse_count(), std::size_t(5));
    int lifts = 0, shown = 0;
    for (const FaultInterval& f : faults) {
      if (f.kind != SimulatedFault::lifted || f.mouse != 2) continue;
      ++lifts;
      const double begin_s = double(f.begin_us) * 1e-6, end_s = double(f.end_us) * 1e-6;
      const auto& row = spans.spans(2);
      shown += std::any_of(row.begin(), row.end(), [&](const HealthSpan& s) {
        return s.health == MouseHealth::silent && s.start_s < end_s && s.end_s > begin_s;
      });
    }
    double others_lifted_s = 0.0, run_s = session.history().t_s().back() - session.history().t_s().front();
    for (std::size_t i : {0, 1, 3, 4})
      for (const HealthSpan& s : spans.spans(i))
        if (s.health == MouseHealth::silent) others_lifted_s += s.end_s - s.start_s;
    qInfo("%d lift-offs of mouse 3, %d shown as lifted; other mice lifted %.2f s of %.1f s", lifts, shown,
          others_lifted_s, run_s);
    QVERIFY2(lifts >= 3, "the drive should lift mouse 3 a few times");
    QCOMPARE(shown, lifts);
    QVERIFY(others_lifted_s < 0.01 * run_s);
  }

  void timeline_legend_and_axes_are_labelled() {
    TrackingSession session;
    MainWindow window(&session);
    session.showSteps(two_mice(), hand_made({{0.1, 0.1, MouseHealth::ok, false}}));
    HealthTimeline* timeline = window.healthTimeline();
    QCOMPARE(timeline->xAxis->label(), QStringLiteral("time (s)"));
    QCOMPARE(timeline->yAxis->label(), QStringLiteral("mouse"));
    // One row per mouse, named as the residual plot's legend names them.
    auto* ticker = dynamic_cast<QCPAxisTickerText*>(timeline->yAxis->ticker().data());
    QVERIFY(ticker);
    QCOMPARE(ticker->ticks().value(0.0), QStringLiteral("mouse 1"));
    QCOMPARE(ticker->ticks().value(1.0), QStringLiteral("mouse 2"));
    // A legend entry per state, in the table's colours (one place for them).
    QStringList names;
    for (int i = 0; i < timeline->legend->itemCount(); ++i) {
      auto* item = qobject_cast<QCPPlottableLegendItem*>(timeline->legend->item(i));
      QVERIFY(item);
      names << item->plottable()->name();
      const MouseHealth h = kHealthLegendOrder[i];
      QCOMPARE(item->plottable()->brush().color(), MiceTableModel::health_color(h));
      QCOMPARE(item->plottable()->name(), MiceTableModel::health_label(h));
    }
    QCOMPARE(names, (QStringList{QStringLiteral("ok"), QStringLiteral("outlier"), QStringLiteral("lifted"),
                                 QStringLiteral("too fast"), QStringLiteral("noisy"), QStringLiteral("dropped events"),
                                 QStringLiteral("unplugged")}));
  }

  void table_tooltip_names_the_device_and_the_reason() {
    TrackingSession session;
    MainWindow window(&session);
    session.showSteps(two_mice(), hand_made({{0.2, 0.3, MouseHealth::ok, false}, {0.21, 0.64, MouseHealth::saturated, false}}));
    MiceTableModel* model = window.miceModel();
    QCOMPARE(model->rowCount(), 2);
    QCOMPARE(model->index(1, MiceTableModel::Status).data().toString(), QStringLiteral("too fast"));
    // Every cell of the row tells it, not only the status cell.
    for (int column = 0; column < MiceTableModel::ColumnCount; ++column) {
      const QString tip = model->index(1, column).data(Qt::ToolTipRole).toString();
      QVERIFY2(tip.contains(QStringLiteral("Mouse B — port usb-2, node /dev/input/event5")), qPrintable(tip));
      QVERIFY2(tip.contains(QStringLiteral("too fast: ") + QString::fromUtf8(explain(MouseHealth::saturated))), qPrintable(tip));
      QVERIFY2(tip.contains(QStringLiteral("sensor speed 0.64 m/s of its 1.00 m/s limit (64 %)")), qPrintable(tip));
      QVERIFY2(tip.contains(QStringLiteral("residual 0.200 mm")), qPrintable(tip));
    }
    const QString ok_tip = model->index(0, MiceTableModel::Name).data(Qt::ToolTipRole).toString();
    QVERIFY2(ok_tip.contains(QStringLiteral("ok: ") + QString::fromUtf8(explain(MouseHealth::ok))), qPrintable(ok_tip));
    QVERIFY2(ok_tip.contains(QStringLiteral("sensor speed 0.21 m/s of its 0.70 m/s limit (30 %)")), qPrintable(ok_tip));
  }

  void table_tooltip_of_a_faulty_run_says_why() {
    TrackingSession session;
    MainWindow window(&session);
    session.setSpeed(0.0);
    QSignalSpy finished(&session, &TrackingSession::finished);
    QVERIFY(window.openSource(faulty_spec()));
    QVERIFY(finished.wait(60000));
    const MouseHealth h = session.history().health(2);
    const QString tip = window.miceModel()->index(2, MiceTableModel::Residual).data(Qt::ToolTipRole).toString();
    QVERIFY2(tip.contains(QStringLiteral("odomice simulated mouse 3 — port sim-3, node /dev/input/sim-3")), qPrintable(tip));
    QVERIFY2(tip.contains(health_label(h) + QStringLiteral(": ") + health_reason(h)), qPrintable(tip));
    QVERIFY2(tip.contains(QStringLiteral("of its 0.70 m/s limit")), qPrintable(tip));
  }

  void gauge_follows_the_sensor_speeds() {
    TrackingSession session;
    MainWindow window(&session);
    SpeedGauge* gauge = window.speedGauge();
    // Mouse 1 (0.7 m/s limit) at 43 %, mouse 2 (1.0 m/s) at 35 %: mouse 1 shown.
    session.showSteps(two_mice(), hand_made({{0.1, 0.1, MouseHealth::ok, false}, {0.3, 0.35, MouseHealth::ok, false}}));
    QCOMPARE(gauge->speedMps(), 0.3);
    QCOMPARE(gauge->limitMps(), 0.7);
    QCOMPARE(gauge->mouse(), std::size_t(0));
    QCOMPARE(gauge->level(), SpeedGauge::Level::normal);
    QCOMPARE(gauge->text(), QStringLiteral("sensor speed 0.30 m/s of 0.70 m/s (mouse 1)"));
    // Mouse 2 at 95 % of its own limit (faster than mouse 1 relative to its
    // own): orange, before the estimator calls it saturated.
    session.showSteps(two_mice(), hand_made({{0.5, 0.95, MouseHealth::ok, false}}));
    QCOMPARE(gauge->speedMps(), 0.95);
    QCOMPARE(gauge->limitMps(), 1.0);
    QCOMPARE(gauge->mouse(), std::size_t(1));
    QCOMPARE(gauge->level(), SpeedGauge::Level::near);
    const QColor near = gauge->barColor();
    // Saturated: red, whatever the fraction shown; the peak of the steps
    // since the last refresh, not only the last step.
    session.showSteps(two_mice(), hand_made({{0.2, 1.2, MouseHealth::saturated, false}, {0.1, 0.2, MouseHealth::ok, false}}));
    QCOMPARE(gauge->speedMps(), 1.2);
    QCOMPARE(gauge->level(), SpeedGauge::Level::saturated);
    QVERIFY(gauge->barColor() != near);
    QVERIFY2(gauge->text().endsWith(QStringLiteral("too fast to track")), qPrintable(gauge->text()));
    // It is in the window, beside the mice table.
    QVERIFY(window.findChild<SpeedGauge*>(QStringLiteral("speed_gauge")) == gauge);
  }

  void gauge_shows_a_speed_of_a_real_run() {
    TrackingSession session;
    MainWindow window(&session);
    session.setSpeed(0.0);
    QSignalSpy finished(&session, &TrackingSession::finished);
    QVERIFY(window.openSource(faulty_spec()));
    QVERIFY(finished.wait(60000));
    SpeedGauge* gauge = window.speedGauge();
    const TrackHistory& history = session.history();
    QVERIFY(gauge->mouse() < history.mouse_count());
    const auto& series = history.sensor_speed_mps(gauge->mouse());
    QVERIFY2(std::find(series.begin(), series.end(), gauge->speedMps()) != series.end(),
             qPrintable(QString::number(gauge->speedMps())));
    QCOMPARE(gauge->limitMps(), kDefaultMaxSensorSpeedMps);
    // The run's speeds are the estimator's (the batches carried them).
    const std::vector<Step> ref = plain_steps(faulty_spec());
    QCOMPARE(series.size(), ref.size());
    for (std::size_t s = 0; s < ref.size(); s += 97) QCOMPARE(series[s], ref[s].sensor_speed_mps[gauge->mouse()]);
  }

  void csv_export_writes_health_and_coasted() {
    // File → Export path CSV writes the CLI's columns, the new ones too.
    TrackingSession session;
    session.showSteps(two_mice(), hand_made({{0.1, 0.1, MouseHealth::ok, false}, {0.1, 0.1, MouseHealth::silent, true}}));
    std::FILE* f = std::tmpfile();
    QVERIFY(session.history().write_csv(f));
    std::string text(std::size_t(std::ftell(f)), '\0');
    std::rewind(f);
    text.resize(std::fread(text.data(), 1, text.size(), f));
    std::fclose(f);
    const QStringList lines = QString::fromStdString(text).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3);
    QVERIFY2(lines[0].endsWith(QStringLiteral(",outlier_0,outlier_1,health_0,health_1,coasted")), qPrintable(lines[0]));
    QVERIFY2(lines[1].endsWith(QStringLiteral(",ok,ok,0")), qPrintable(lines[1]));
    QVERIFY2(lines[2].endsWith(QStringLiteral(",ok,silent,1")), qPrintable(lines[2]));
  }

  void coasting_warns_in_the_status_line() {
    TrackingSession session;
    MainWindow window(&session);
    StatusLine* status = window.statusLine();
    session.showSteps(two_mice(), hand_made({{0.1, 0.1, MouseHealth::ok, false}}));
    QVERIFY(!status->coastingShown());
    session.showSteps(two_mice(), hand_made({{0.1, 0.1, MouseHealth::silent, false}, {0.1, 0.1, MouseHealth::silent, true}}));
    QVERIFY(status->coastingShown());
    QCOMPARE(status->coastingLabel()->text(), QStringLiteral("⚠ no mouse trusted — pose guessed from the last motion"));
    QVERIFY(window.statusBar()->isAncestorOf(status->coastingLabel()));
    // A coast that is over stays up a moment (kCoastHoldMs), then goes.
    session.showSteps(two_mice(), hand_made({{0.1, 0.1, MouseHealth::silent, true}, {0.1, 0.1, MouseHealth::ok, false}}));
    QVERIFY(status->coastingShown());
    QTRY_VERIFY_WITH_TIMEOUT(!status->coastingShown(), StatusLine::kCoastHoldMs + 2000);
  }
};

QTEST_MAIN(TestHealthViews)
#include "tst_health_views.moc"
