// SPDX-License-Identifier: GPL-3.0-or-later
// The window's functions a team uses after (or during) a run, driven through
// its menu actions and dialogs as a user would (offscreen): the A/B re-run,
// the measured end mark, exports, persistent settings, errors in the window
// and the live reader's counters in the status bar.
//
// Truth for each check: the CLI's own tracking loop on the same recording
// (gui_test_support.hpp), the simulator's true path, and files read back with
// the core's own readers.
#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QScopeGuard>
#include <QImage>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "app_settings.hpp"
#include "gui_test_support.hpp"
#include "main_window.hpp"
#include "model/source_opening.hpp"
#include "mouse_colors.hpp"
#include "odomice/pose_csv.hpp"
#include "tracking_session.hpp"
#include "views/path_view.hpp"
#include "views/residual_plot.hpp"
#include "views/twist_plot.hpp"

using namespace odomice;
using namespace odomice::ui;
using namespace odomice::gui_test;

namespace {

// Same frames, same estimator, same options: the A/B path must END exactly
// where `odomice track` ends, not merely near it (1e-9 m is far below any
// physical effect and far above nothing).
constexpr double kSamePoseM = 1e-9;

// 1800 steps at 0.25 m/s on a circle of r = 0.4 m; mouse 2 an outlier in
// every step (a faulty mouse).
StepBatch circle_with_a_faulty_mouse() {
  StepBatch b(4);
  for (std::size_t s = 0; s < 1800; ++s) {
    StepRow row;
    row.t_s = 0.01 * double(s + 1);
    const double a = 0.00625 * double(s + 1);
    row.pose = {0.4 * std::sin(a), 0.4 * (1.0 - std::cos(a)), a};
    row.duration_s = 0.01;
    b.steps.push_back(row);
    for (std::size_t m = 0; m < 4; ++m) {
      b.residual_m.push_back(m == 2 ? 5e-4 : 1e-5);
      b.outlier.push_back(m == 2 ? 1 : 0);
      b.health.push_back(m == 2 ? MouseHealth::outlier : MouseHealth::ok);
    }
  }
  return b;
}

QAction* action(MainWindow& window, const char* name) {
  return window.findChild<QAction*>(QString::fromLatin1(name));
}

// File dialog answer: choose `path` (empty: cancel) with the name filter
// of its suffix, then accept it (Qt's own dialog: there is no native one
// offscreen). A check that fails closes the dialog too, so the
// test fails instead of hanging in it.
ModalAnswers::Answer choose_file(const QString& path) {
  return [path](QWidget* w) {
    auto* dialog = qobject_cast<QFileDialog*>(w);
    QVERIFY2(dialog, qPrintable(QStringLiteral("expected a file dialog, got %1").arg(QString::fromLatin1(w->metaObject()->className()))));
    auto cleanup = qScopeGuard([dialog] { if (dialog->isVisible()) dialog->reject(); });
    if (path.isEmpty()) return;
    const QString suffix = QStringLiteral("*.") + QFileInfo(path).suffix();
    for (const QString& filter : dialog->nameFilters())
      if (filter.contains(suffix)) dialog->selectNameFilter(filter);
    // Type the name into the dialog's file name field, as a user does
    // (selectFile() leaves the field alone while it has the focus).
    dialog->setDirectory(QFileInfo(path).absolutePath());
    auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
    QVERIFY(name);
    name->setText(QFileInfo(path).fileName());
    QCOMPARE(dialog->selectedFiles().value(0), path);
    // What its Open / Save button does. (The button itself is enabled only
    // after the dialog's file model caught up, which is racy offscreen;
    // QFileDialog::accept, public through QDialog, runs the same checks.)
    static_cast<QDialog*>(dialog)->accept();
    QVERIFY2(!dialog->isVisible(), qPrintable(path));
  };
}

ModalAnswers::Answer choose_item(const QString& item) {
  return [item](QWidget* w) {
    auto* dialog = qobject_cast<QInputDialog*>(w);
    QVERIFY(dialog);
    auto* combo = dialog->findChild<QComboBox*>();
    QVERIFY(combo);
    const int index = combo->findText(item);
    QVERIFY(index >= 0);
    combo->setCurrentIndex(index);
    auto* box = dialog->findChild<QDialogButtonBox*>();
    QVERIFY(box && box->button(QDialogButtonBox::Ok));
    QTest::mouseClick(box->button(QDialogButtonBox::Ok), Qt::LeftButton);
  };
}

// Types a value into a spin box like a user: select all, type, Tab.
void type_into(QDoubleSpinBox* box, double value) {
  box->setFocus();
  box->selectAll();
  QTest::keyClicks(box, QString::number(value, 'f', box->decimals()));
  QTest::keyClick(box, Qt::Key_Tab);
}

bool run_to_end(TrackingSession& session, MainWindow& window, const SourceSpec& spec) {
  session.setSpeed(0.0);
  QSignalSpy finished(&session, &TrackingSession::finished);
  if (!window.openSource(spec)) return false;
  return finished.wait(60000);
}

SourceSpec recording_spec(const std::string& rec, const std::string& cal) {
  SourceSpec spec;
  spec.kind = SourceKind::recording;
  spec.recording_path = rec;
  spec.calibration_path = cal;
  return spec;
}

// A Source standing for live mice: the simulator's frames as fast as they
// are read, real time for the window (no pacing, no seek); ten minutes of
// driving, so it is still "plugged in" while the test looks.
class FakeLiveSource final : public Source {
 public:
  FakeLiveSource() : inner_(make_simulator(default_simulated_robot(), options())) {}
  static SimulationOptions options() {
    SimulationOptions o;
    o.duration_s = 600.0;
    return o;
  }
  std::vector<DeviceInfo> devices() const override { return inner_->devices(); }
  Result<std::size_t> read(std::span<Frame> out) override { return inner_->read(out.first(std::min<std::size_t>(out.size(), 64))); }
  bool at_end() const override { return inner_->at_end(); }
  std::string description() const override { return "live mice (fake)"; }

 private:
  std::unique_ptr<Source> inner_;
};

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // Settings in a temporary directory under a test organisation, never the user's.
    QCoreApplication::setOrganizationName(QStringLiteral("odomice-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_main_window"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("settings")));
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("settings")));
    QVERIFY(AppSettings().lastCalibration().isEmpty());  // a fresh settings file

    cal_a_ = dir_.filePath(QStringLiteral("cal_a.json"));
    cal_b_ = dir_.filePath(QStringLiteral("cal_b.json"));
    Calibration a = calibration_of(default_simulated_robot());
    QVERIFY(save_calibration(a, cal_a_.toStdString()).ok());
    // B: every resolution 2 % high, as a calibration on another surface
    // might come out — the robot seems to drive 2 % less far.
    Calibration b = a;
    for (auto& m : b.mice) {
      m.counts_per_m.x *= 1.02;
      m.counts_per_m.y *= 1.02;
    }
    QVERIFY(save_calibration(b, cal_b_.toStdString()).ok());
    rec_ = dir_.filePath(QStringLiteral("square.yaml"));
    QVERIFY(write_simulated_recording(rec_.toStdString(), Scenario::square, 5));
  }

  void ab_overlay_ends_where_cli_ends() {
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    QVERIFY(run_to_end(session, window, recording_spec(rec_.toStdString(), cal_a_.toStdString())));
    const Pose2 a = session.history().pose();
    const Pose2 cli_a = track_like_cli(rec_.toStdString(), cal_a_.toStdString());
    QVERIFY2(std::hypot(a.x_m - cli_a.x_m, a.y_m - cli_a.y_m) < kSamePoseM, qPrintable(pose_text(a) + QStringLiteral(" vs ") + pose_text(cli_a)));

    // B = another calibration, same method: the dialogs are answered as a user would.
    {
      ModalAnswers answers({choose_file(cal_b_), choose_item(QStringLiteral("twist"))});
      QSignalSpy done(&window, &MainWindow::abFinished);
      action(window, "action_ab")->trigger();
      QCOMPARE(answers.answered(), 2);
      QVERIFY(done.count() == 1 || done.wait(60000));
      QCOMPARE(done.at(0).at(0).toBool(), true);
    }
    auto overlay = window.pathView()->overlayFinalPose();
    QVERIFY(overlay.has_value());
    const Pose2 cli_b = track_like_cli(rec_.toStdString(), cal_b_.toStdString());
    QVERIFY2(std::abs(overlay->x_m - cli_b.x_m) < kSamePoseM && std::abs(overlay->y_m - cli_b.y_m) < kSamePoseM &&
                 std::abs(overlay->phi_rad - cli_b.phi_rad) < kSamePoseM,
             qPrintable(pose_text(*overlay) + QStringLiteral(" vs CLI ") + pose_text(cli_b)));
    // The message gives |A − B| in mm to 0.1 mm; 2 % on the square's 2 m is
    // tens of mm, so B is visibly another path (not A drawn twice).
    const double ab_mm = std::hypot(a.x_m - cli_b.x_m, a.y_m - cli_b.y_m) * 1e3;
    QVERIFY2(ab_mm > 5.0, qPrintable(QString::number(ab_mm)));
    const QString message = window.statusBar()->currentMessage();
    QVERIFY2(message.contains(QStringLiteral("cal_b.json")), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("ends %1 mm from A").arg(ab_mm, 0, 'f', 1)), qPrintable(message));

    // B = the paper's method with the current calibration (file dialog cancelled).
    {
      ModalAnswers answers({choose_file(QString()), choose_item(QStringLiteral("paper"))});
      QSignalSpy done(&window, &MainWindow::abFinished);
      action(window, "action_ab")->trigger();
      QVERIFY(done.count() == 1 || done.wait(60000));
      QCOMPARE(done.at(0).at(0).toBool(), true);
    }
    EstimatorOptions paper;
    paper.method = Method::paper;
    const Pose2 cli_paper = track_like_cli(rec_.toStdString(), cal_a_.toStdString(), paper);
    overlay = window.pathView()->overlayFinalPose();
    QVERIFY(overlay.has_value());
    QVERIFY2(std::abs(overlay->x_m - cli_paper.x_m) < kSamePoseM && std::abs(overlay->y_m - cli_paper.y_m) < kSamePoseM &&
                 std::abs(overlay->phi_rad - cli_paper.phi_rad) < kSamePoseM,
             qPrintable(pose_text(*overlay) + QStringLiteral(" vs CLI paper ") + pose_text(cli_paper)));
    QVERIFY(window.statusBar()->currentMessage().contains(QStringLiteral("paper")));
  }

  void end_mark_shows_the_error() {
    // The simulator knows where the robot really ended; the "tape measure"
    // says 30 mm further and 40 mm to the right of it.
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    SourceSpec spec;
    spec.simulation.duration_s = 0.0;  // the default ~2.5 m of arcs
    QVERIFY(run_to_end(session, window, spec));
    QVERIFY(!session.truth().empty());
    const Pose2 truth = session.truth().back().pose;
    const double mark_x = std::round((truth.x_m + 0.030) * 1e4) / 1e4;  // the dialog takes 0.1 mm
    const double mark_y = std::round((truth.y_m - 0.040) * 1e4) / 1e4;

    ModalAnswers answers({[&](QWidget* dialog) {
      auto* x = dialog->findChild<QDoubleSpinBox*>(QStringLiteral("end_x"));
      auto* y = dialog->findChild<QDoubleSpinBox*>(QStringLiteral("end_y"));
      QVERIFY(x && y);
      type_into(x, mark_x);
      type_into(y, mark_y);
      QTest::mouseClick(dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
    }});
    action(window, "action_mark_end")->trigger();
    QCOMPARE(answers.answered(), 1);

    const Pose2 est = session.history().pose();
    const double expected_m = std::hypot(est.x_m - mark_x, est.y_m - mark_y);
    QVERIFY(window.pathView()->endErrorM().has_value());
    QVERIFY2(std::abs(*window.pathView()->endErrorM() - expected_m) < 1e-12,
             qPrintable(QStringLiteral("%1 vs %2").arg(*window.pathView()->endErrorM()).arg(expected_m)));
    const QString shown = QStringLiteral("end error %1 mm").arg(expected_m * 1e3, 0, 'f', 1);
    QCOMPARE(window.pathView()->endErrorText(), shown);
    QVERIFY2(window.statusBar()->currentMessage().contains(shown), qPrintable(window.statusBar()->currentMessage()));
    // The estimate is within a few mm of the truth on this drive (noise and
    // quantisation of healthy mice), so the shown error is the 50 mm offset
    // give or take those few mm: the number is about the mark, not noise.
    QVERIFY2(std::abs(expected_m - 0.050) < 0.005, qPrintable(QString::number(expected_m)));
  }

  void exports_write_csv_png_pdf() {
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    QVERIFY(run_to_end(session, window, recording_spec(rec_.toStdString(), cal_a_.toStdString())));
    QTest::qWait(50);  // let the queued replots land

    const QString csv = dir_.filePath(QStringLiteral("path.csv"));
    {
      ModalAnswers answers({choose_file(csv)});
      action(window, "action_export_csv")->trigger();
      QCOMPARE(answers.answered(), 1);
    }
    auto rows = read_pose_csv(csv.toStdString());
    QVERIFY2(rows.ok(), rows.ok() ? "" : rows.error().message.c_str());
    const auto& history = session.history();
    QCOMPARE(rows->size(), history.size());
    // %.9g / %.6f in the CSV: 1e-8 relative (or 1e-9 m absolute) for poses, 1 µs for time.
    const Pose2 last = history.pose();
    const Pose2 read = rows->back().pose;
    auto near = [](double a, double b) { return std::abs(a - b) <= 1e-8 * std::max(1.0, std::abs(b)); };
    QVERIFY2(near(read.x_m, last.x_m) && near(read.y_m, last.y_m) && near(read.phi_rad, last.phi_rad),
             qPrintable(pose_text(read) + QStringLiteral(" vs ") + pose_text(last)));
    QVERIFY(std::abs(rows->back().t_s - history.t_s().back()) < 1e-6);
    QVERIFY(std::abs(rows->front().t_s - history.t_s().front()) < 1e-6);

    const QString png = dir_.filePath(QStringLiteral("path.png"));
    {
      ModalAnswers answers({choose_file(png)});
      action(window, "action_export_path_plot")->trigger();
      QCOMPARE(answers.answered(), 1);
    }
    QImage image(png);
    QVERIFY2(!image.isNull(), qPrintable(png));
    // Saved at 2× the view's size (crisp in a report).
    QCOMPARE(image.size(), window.pathView()->size() * 2);
    QVERIFY(image.width() >= 400 && image.height() >= 300);
    // Something was drawn: a blank or single-colour image has only a few colours.
    std::set<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
      for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 20, qPrintable(QString::number(colours.size())));

    const QString pdf = dir_.filePath(QStringLiteral("residuals.pdf"));
    {
      ModalAnswers answers({choose_file(pdf)});
      action(window, "action_export_residual_plot")->trigger();
      QCOMPARE(answers.answered(), 1);
    }
    QFile file(pdf);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(file.read(5), QByteArray("%PDF-"));
    QVERIFY(file.size() > 1000);

    // A file name the exporter cannot do: the reason is in the window.
    QVERIFY(!window.exportPlotTo(window.twistPlot(), dir_.filePath(QStringLiteral("twist.bmp"))));
    QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("twist.bmp: choose a .png or .pdf")),
             qPrintable(window.statusBar()->currentMessage()));
  }

  void settings_persist_across_windows() {
    {
      TrackingSession session;
      MainWindow window(&session);
      window.show();
      QVERIFY(window.openSource(recording_spec(rec_.toStdString(), cal_a_.toStdString())));
      window.findChild<QDockWidget*>(QStringLiteral("twist_dock"))->hide();
      window.close();  // saves the layout
    }
    // A new window (as after a restart) with an empty session spec.
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    QCOMPARE(AppSettings().lastCalibration(), cal_a_);
    auto* recent = window.findChild<QMenu*>(QStringLiteral("recent_menu"));
    QVERIFY(recent && !recent->actions().isEmpty());
    QCOMPARE(recent->actions().first()->text(), rec_);
    QVERIFY(window.findChild<QDockWidget*>(QStringLiteral("twist_dock"))->isHidden());
    // The recent entry opens with the remembered calibration.
    QVERIFY(session.spec().calibration_path.empty());
    recent->actions().first()->trigger();
    QVERIFY(session.isOpen());
    QCOMPARE(QString::fromStdString(session.spec().recording_path), rec_);
    QCOMPARE(QString::fromStdString(session.spec().calibration_path), cal_a_);
    QVERIFY(window.windowTitle().contains(QStringLiteral("cal_a.json")));
    window.findChild<QDockWidget*>(QStringLiteral("twist_dock"))->show();
    window.close();
  }

  void errors_reach_the_window() {
    TrackingSession session;
    MainWindow window(&session);
    window.show();

    // A recording corrupt in the middle: the error arrives from the
    // acquisition thread, naming the file and the line.
    QFile good(rec_);
    QVERIFY(good.open(QIODevice::ReadOnly));
    QStringList lines = QString::fromUtf8(good.readAll()).split(QLatin1Char('\n'));
    int events_seen = 0, bad_line = -1;
    for (int i = 0; i < lines.size(); ++i) {
      if (lines[i].contains(QStringLiteral("- [")) && ++events_seen == 2000) {
        lines[i] = QStringLiteral("      - [  3, 500000,   2,   0, banana]");
        bad_line = i + 1;
        break;
      }
    }
    QVERIFY(bad_line > 0);
    const QString corrupt = dir_.filePath(QStringLiteral("corrupt.yaml"));
    {
      QFile out(corrupt);
      QVERIFY(out.open(QIODevice::WriteOnly));
      out.write(lines.join(QLatin1Char('\n')).toUtf8());
    }
    session.setSpeed(0.0);
    window.openSource(recording_spec(corrupt.toStdString(), cal_a_.toStdString()));
    const QString where = QStringLiteral("corrupt.yaml:%1").arg(bad_line);
    QTRY_VERIFY2_WITH_TIMEOUT(window.statusBar()->currentMessage().contains(where),
                              qPrintable(window.statusBar()->currentMessage() + QStringLiteral(" lacks ") + where), 20000);
    QVERIFY(window.statusBar()->currentMessage().startsWith(QStringLiteral("Error: ")));
    QTest::qWait(200);  // the run's end must not hide the error
    QVERIFY(window.statusBar()->currentMessage().contains(where));

    // A calibration with a bad field: the file and the field.
    const QString bad_cal = dir_.filePath(QStringLiteral("bad_cal.json"));
    {
      QFile in(cal_a_);
      QVERIFY(in.open(QIODevice::ReadOnly));
      QString text = QString::fromUtf8(in.readAll());
      const auto at = text.indexOf(QStringLiteral("\"theta_rad\""));
      QVERIFY(at >= 0);
      text.insert(text.indexOf(QLatin1Char(':'), at) + 1, QStringLiteral(" \"north\", \"ignored\":"));
      QFile out(bad_cal);
      QVERIFY(out.open(QIODevice::WriteOnly));
      out.write(text.toUtf8());
    }
    QVERIFY(!window.openSource(recording_spec(rec_.toStdString(), bad_cal.toStdString())));
    const QString message = window.statusBar()->currentMessage();
    QVERIFY2(message.contains(QStringLiteral("bad_cal.json")) && message.contains(QStringLiteral("theta_rad")), qPrintable(message));

    // A warning of the core (recording cut off mid-frame) is shown too.
    const QString cut = dir_.filePath(QStringLiteral("cut.yaml"));
    {
      QFile in(rec_);
      QVERIFY(in.open(QIODevice::ReadOnly));
      QStringList all = QString::fromUtf8(in.readAll()).split(QLatin1Char('\n'));
      // Drop the last device's final SYN_REPORT (type 0 code 0) and what follows.
      int last_syn = -1;
      for (int i = 0; i < all.size(); ++i)
        if (all[i].contains(QRegularExpression(QStringLiteral("\\[\\s*\\d+,\\s*\\d+,\\s*0,\\s*0,\\s*0\\]")))) last_syn = i;
      QVERIFY(last_syn > 0);
      all = all.mid(0, last_syn);
      QFile out(cut);
      QVERIFY(out.open(QIODevice::WriteOnly));
      out.write(all.join(QLatin1Char('\n')).toUtf8());
    }
    QVERIFY(window.openSource(recording_spec(cut.toStdString(), cal_a_.toStdString())));
    QTRY_VERIFY2_WITH_TIMEOUT(window.statusBar()->currentMessage().startsWith(QStringLiteral("Warning: ")) &&
                                  window.statusBar()->currentMessage().contains(QStringLiteral("cut.yaml")),
                              qPrintable(window.statusBar()->currentMessage()), 30000);
  }

  void live_counters_in_the_status_bar() {
    TrackingSession session;
    MainWindow window(&session);
    window.show();
    std::atomic<std::uint64_t> overflowed{3}, late{7};
    OpenedSource opened;
    opened.source = std::make_unique<FakeLiveSource>();
    opened.mice = calibration_of(default_simulated_robot()).mice;
    auto map = match_devices(calibration_of(default_simulated_robot()), opened.source->devices());
    QVERIFY(map.ok());
    opened.device_to_mouse = *map;
    opened.description = "live mice (fake)";
    opened.calibration_label = "cal_a.json";
    opened.real_time = true;
    opened.live_counters = [&] { return LiveCounters{overflowed.load(), late.load()}; };
    SourceSpec spec;
    spec.kind = SourceKind::live;
    spec.calibration_path = cal_a_.toStdString();
    session.open(std::move(opened), spec);
    QLabel* label = window.liveLabel();
    QTRY_VERIFY(label->isVisible());
    QTRY_COMPARE(label->text(), QStringLiteral("lost (queue full): 3   late: 7"));
    overflowed = 12;
    late = 40;
    QTRY_COMPARE_WITH_TIMEOUT(label->text(), QStringLiteral("lost (queue full): 12   late: 40"), 10000);
    // Not live: the counters are gone.
    QVERIFY(window.openSource(SourceSpec{}));
    QVERIFY(!label->isVisible());
    session.close();  // joins the worker before `overflowed` goes out of scope
  }

  void estimated_path_arcs_look_round() {
    // The path view strokes the estimated path through its decimation level
    // and a sleeve (views/cached_curve.hpp): on a circle of r = 0.4 m at the view's
    // scale (2.0 mm/px) no drawn vertex may turn more than 5° (now 3.6°,
    // 181 points). With the sleeve at a quarter of the level (0.5 px) they
    // turned 7.9° (83 points): the polygonal look of
    // docs/screenshots/odomice-gui-remote.png.
    TrackingSession session;
    session.showSteps(calibration_of(default_simulated_robot()).mice, circle_with_a_faulty_mouse());
    PathView view(&session);
    view.resize(700, 700);
    view.show();
    view.replot();
    view.refresh();
    const auto& data = *view.estimatedCurve()->data();
    QVERIFY(data.size() > 20);
    double worst_deg = 0.0;
    for (int i = 1; i + 1 < data.size(); ++i) {
      const auto &p = data.at(i - 1), &q = data.at(i), &r = data.at(i + 1);
      const double a0 = std::atan2(q->value - p->value, q->key - p->key), a1 = std::atan2(r->value - q->value, r->key - q->key);
      worst_deg = std::max(worst_deg, std::abs(std::remainder(a1 - a0, 2 * M_PI)) * 180 / M_PI);
    }
    QVERIFY2(worst_deg <= 5.0, qPrintable(QStringLiteral("a vertex turns %1 deg (%2 points drawn)").arg(worst_deg).arg(data.size())));
  }

  void outlier_marks_leave_the_faulty_track_readable() {
    // A faulty mouse is an outlier in (nearly) every step: its marks cover
    // its whole track. Drawn as they are, the track must still show: its
    // pixels (mouse colour, drawn without the marks) keep that colour with
    // the marks drawn, and nothing is painted over strongly beside it. The opaque
    // 9 px crosses drawn before painted over 45 % of the track's 4 px
    // neighbourhood (the track's own pixels stayed: it was drawn over them,
    // a 1 px line in a red band); the light discs 3 % (where two overlap).
    TrackingSession session;
    session.showSteps(calibration_of(default_simulated_robot()).mice, circle_with_a_faulty_mouse());
    PathView view(&session);
    view.resize(700, 700);
    view.show();
    view.replot();   // lays out the axis rect: the marks' cells are in pixels
    view.refresh();
    QVERIFY2(view.drawnOutlierMarks() > 50, qPrintable(QString::number(view.drawnOutlierMarks())));
    const QImage with = view.toPixmap(700, 700).toImage();
    view.outlierMarks()->setVisible(false);
    const QImage without = view.toPixmap(700, 700).toImage();
    const QColor track = mouse_color(2);
    const auto near_track = [&](QRgb c) {
      return std::abs(qRed(c) - track.red()) + std::abs(qGreen(c) - track.green()) +
                 std::abs(qBlue(c) - track.blue()) < 60;
    };
    // Painted over strongly: > 250 of 765 in RGB from what was there (the
    // light marks on white: 151; opaque red 485, black 765).
    const auto strongly_painted = [](QRgb was, QRgb is) {
      return std::abs(qRed(was) - qRed(is)) + std::abs(qGreen(was) - qGreen(is)) + std::abs(qBlue(was) - qBlue(is)) > 250;
    };
    std::size_t track_px = 0, kept_px = 0, around_px = 0, red_px = 0;
    for (int y = 4; y < without.height() - 4; ++y)
      for (int x = 4; x < without.width() - 4; ++x) {
        if (!near_track(without.pixel(x, y))) continue;
        ++track_px;
        kept_px += near_track(with.pixel(x, y));
        for (int dy = -4; dy <= 4; dy += 2)
          for (int dx = -4; dx <= 4; dx += 2) {
            if (near_track(without.pixel(x + dx, y + dy))) continue;
            ++around_px;
            red_px += strongly_painted(without.pixel(x + dx, y + dy), with.pixel(x + dx, y + dy));
          }
      }
    QVERIFY2(track_px > 300, qPrintable(QString::number(track_px)));  // a 3 m track, 1 px pen (its core pixels)
    const double kept = double(kept_px) / double(track_px), red = double(red_px) / double(around_px);
    // The track is drawn over its marks: (nearly) all of its pixels stay;
    // beside it the marks are a light band.
    QVERIFY2(kept > 0.9 && red < 0.1,
             qPrintable(QStringLiteral("%1 of the track's pixels kept, %2 of its neighbourhood painted over")
                            .arg(kept, 0, 'f', 3).arg(red, 0, 'f', 3)));
  }

 private:
  QTemporaryDir dir_;
  QString cal_a_, cal_b_, rec_;
};

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
