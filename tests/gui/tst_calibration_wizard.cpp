// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration wizard driven as a user drives it (offscreen): clicks on
// its buttons, values typed into its boxes, on the simulator's maneuvers.
//
// Truth: the simulator's true mice (the saved file's parameters), the bytes
// of the previous calibration file (Cancel), the step machine's recorded
// maneuvers (a redo replaces only its own), and the solver's warnings.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "calibration_wizard/calibration_wizard.hpp"
#include "calibration_wizard/export_page.hpp"
#include "calibration_wizard/frame_feed.hpp"
#include "calibration_wizard/maneuver_page.hpp"
#include "calibration_wizard/step_panel.hpp"
#include "calibration_wizard/umbmark_page.hpp"
#include "gui_test_support.hpp"
#include "main_window.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/recording.hpp"
#include "odomice/umbmark.hpp"
#include "tracking_session.hpp"
#include "wizard_test_support.hpp"

using namespace odomice;
using namespace odomice::ui;
using namespace odomice::wizard_test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Issue 3's accuracy targets for the joint method with a 0.55 m push, a
// 0.55 m lateral push and one CCW turn (4 mice, noise, 125–1000 Hz): worst
// mouse 0.05° / 0.5 mm / 0.3 %; tst_calibration measures 0.021–0.053° /
// 0.13–0.28 mm / 0.07–0.13 % over seeds. The wizard must hand the solver the
// same maneuvers: a wiring fault (a wrong value, sign or maneuver) costs
// degrees, centimetres and per cent, far outside these.
constexpr double kThetaTolRad = 0.05 * kDeg;
constexpr double kPositionTolM = 0.5e-3;
constexpr double kResolutionTolRel = 0.003;

QStringList warnings(W& w) {
  QStringList out;
  auto* list = w.page(W::kResults)->findChild<QListWidget*>(QStringLiteral("warnings"));
  for (int i = 0; list && i < list->count(); ++i) out << list->item(i)->text();
  return out;
}

QByteArray bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Live mice stood in for by the simulator: a forward push handed over in
// small batches, with "nothing new" between them as a live reader's queue
// (the wizard drains it on its timer), then silence.
class FakeLiveSource final : public Source {
 public:
  FakeLiveSource() {
    SimulationOptions o;
    o.scenario = Scenario::forward;
    o.seed = 7;
    inner_ = make_simulator(default_simulated_robot(), o);
  }
  std::vector<DeviceInfo> devices() const override { return inner_->devices(); }
  Result<std::size_t> read(std::span<Frame> out) override {
    if ((calls_++ % 2) == 1) return std::size_t{0};
    return inner_->read(out.first(std::min<std::size_t>(out.size(), 400)));
  }
  bool at_end() const override { return false; }  // live mice never end
  std::string description() const override { return "fake live mice"; }
  bool drained() const { return inner_->at_end(); }

 private:
  std::unique_ptr<Source> inner_;
  int calls_ = 0;
};

}  // namespace

class TestCalibrationWizard : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("odomice-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_calibration_wizard"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("settings")));
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("settings")));
  }

  // Mice → push → spin → lateral → drive → results → save → export →
  // UMBmark, every maneuver simulated; the saved parameters against the
  // simulator's true mice.
  void whole_wizard_on_the_simulator() {
    const QString file = path("whole.json");
    W w(simulator_options(file.toStdString()));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCOMPARE(w.currentId(), int(W::kMice));
    QCOMPARE(w.page(W::kMice)->findChild<QTableWidget*>(QStringLiteral("mice_table"))->rowCount(), 4);
    shot(w, "1-mice");
    next(w, W::kForward);
    QCOMPARE(w.stepPanel()->stateOf(CalibrationStep::forward), StepState::todo);
    record(w, 0.55);
    QCOMPARE(w.stepPanel()->stateOf(CalibrationStep::forward), StepState::done);
    // The live panel kept the push's end: raw-count distance within 3 % of
    // 0.55 m (udev DPI seeds; the axes differ by up to 1.7 %), straight.
    const QString distance = page_text(w.currentPage(), "distance_text");
    QVERIFY2(distance.contains(QStringLiteral("of 0.550 m")), qPrintable(distance));
    shot(w, "2-forward");
    next(w, W::kSpin);
    record(w, 1.0);
    shot(w, "3-spin");
    next(w, W::kLateral);
    record(w, 0.55);
    shot(w, "4-lateral");
    next(w, W::kDrive);
    auto* duration = w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("duration"));
    type_into(duration, 20);
    record(w, 0);
    shot(w, "5-drive");
    next(w, W::kResults);
    QVERIFY2(page_text(w.currentPage(), "solve_error").isEmpty(), qPrintable(page_text(w.currentPage(), "solve_error")));
    auto* table = w.currentPage()->findChild<QTableWidget*>(QStringLiteral("results_table"));
    QCOMPARE(table->rowCount(), 4);
    QVERIFY2(table->item(0, 1)->text().contains(QStringLiteral("±")), qPrintable(table->item(0, 1)->text()));
    QCOMPARE(w.currentPage()->findChild<QListWidget*>(QStringLiteral("residuals"))->count(), 4);
    QVERIFY(!w.context()->steps().result()->axes_tied);
    shot(w, "6-results");
    next(w, W::kSave);
    type_into(w.currentPage()->findChild<QLineEdit*>(QStringLiteral("surface")), QStringLiteral("test table"));
    QCOMPARE(w.currentPage()->findChild<QLineEdit*>(QStringLiteral("save_path"))->text(), file);
    QVERIFY(!QFile::exists(file));
    shot(w, "7-save");
    next(w, W::kExport);
    QCOMPARE(w.stepPanel()->stateOf(CalibrationStep::saved), StepState::done);

    auto saved = load_calibration(file.toStdString());
    QVERIFY2(saved.ok(), saved.ok() ? "" : saved.error().message.c_str());
    QCOMPARE(saved->surface, std::string("test table"));
    const Calibration truth = calibration_of(default_simulated_robot());
    QCOMPARE(saved->mice.size(), truth.mice.size());
    double worst_theta = 0, worst_pos = 0, worst_res = 0;
    for (std::size_t i = 0; i < truth.mice.size(); ++i) {
      const MouseModel &s = saved->mice[i], &t = truth.mice[i];
      QCOMPARE(s.device.port, t.device.port);
      worst_theta = std::max(worst_theta, std::abs(wrap_angle(s.theta_rad - t.theta_rad)));
      worst_pos = std::max(worst_pos, std::hypot(s.position_m.x - t.position_m.x, s.position_m.y - t.position_m.y));
      worst_res = std::max({worst_res, std::abs(s.counts_per_m.x / t.counts_per_m.x - 1),
                            std::abs(s.counts_per_m.y / t.counts_per_m.y - 1)});
    }
    qInfo("worst mouse: theta %.4f deg, position %.3f mm, resolution %.3f %%", worst_theta / kDeg, worst_pos * 1e3,
          worst_res * 100);
    QVERIFY2(worst_theta < kThetaTolRad, qPrintable(QString::number(worst_theta / kDeg)));
    QVERIFY2(worst_pos < kPositionTolM, qPrintable(QString::number(worst_pos * 1e3)));
    QVERIFY2(worst_res < kResolutionTolRel, qPrintable(QString::number(worst_res * 100)));

    // Export: the C header of the saved file.
    const QString header = path("whole.h");
    QVERIFY(w.exportPage()->exportTo(ExportFormat::c_header, header).ok());
    QVERIFY(bytes(header).contains("#define ODOMICE_CALIBRATION_MOUSE_COUNT 4"));
    shot(w, "8-export");

    // UMBmark: one simulated square each way, the measured end filled in
    // from the simulator's truth; the check lands in the saved file.
    next(w, W::kUmbmark);
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("umbmark_side")), 0.5);
    for (const char* run : {"umbmark_cw", "umbmark_ccw"}) {
      click(button(w.currentPage(), run));
      QTRY_VERIFY(button(w.currentPage(), "umbmark_add")->isEnabled());
      const QString note = page_text(w.currentPage(), "umbmark_truth_note");
      QVERIFY2(note.contains(QStringLiteral("simulator's true end")), qPrintable(note));
      click(button(w.currentPage(), "umbmark_add"));
    }
    const QString result = page_text(w.currentPage(), "umbmark_result");
    QVERIFY2(result.contains(QStringLiteral("E_max,syst")), qPrintable(result));
    shot(w, "9-umbmark");
    auto checked = load_calibration(file.toStdString());
    QVERIFY(checked.ok());
    auto kept = umbmark_of(*checked);
    QVERIFY(kept.ok() && kept->has_value());
    QCOMPARE((*kept)->runs.size(), std::size_t(2));
    QCOMPARE((*kept)->e_max_syst_m, w.umbmarkPage()->result()->e_max_syst_m);
    // A closed 0.5 m square: the truth ends at the start (within 0.1 mm of
    // float rounding), and odometry with this calibration within 2 cm —
    // calibrate-then-track measured 4.6 mm over 4 × 0.5 m in session 1; a
    // wrong turn direction or scale would miss by decimetres.
    for (const UmbmarkRun& r : (*kept)->runs) {
      QVERIFY(std::hypot(r.measured_end_m.x, r.measured_end_m.y) < 1e-4);
      QVERIFY2(std::hypot(r.estimated_end_m.x, r.estimated_end_m.y) < 0.02,
               qPrintable(QStringLiteral("(%1, %2)").arg(r.estimated_end_m.x).arg(r.estimated_end_m.y)));
    }
    QVERIFY(saved->surface == checked->surface && checked->mice.size() == 4);
    click(w.button(QWizard::FinishButton));
    QVERIFY(!w.isVisible());
  }

  // With a previous calibration: the results compare with it; Cancel at the
  // Save page leaves the file byte-identical.
  void cancel_keeps_the_previous_file() {
    const QString file = path("previous.json");
    Calibration old = calibration_of(default_simulated_robot());
    old.surface = "old surface";
    old.mice[0].theta_rad += 0.01;  // visibly different from what the wizard will find
    QVERIFY(save_calibration(old, file.toStdString()).ok());
    const QByteArray before = bytes(file);
    QVERIFY(!before.isEmpty());

    W w(simulator_options(file.toStdString(), file.toStdString()));
    w.show();
    next(w, W::kForward);
    record_push_and_spin(w);
    // With the previous calibration the live angle is known: one turn.
    const QString angle = page_text(w.currentPage(), "angle");
    QVERIFY2(angle.contains(QStringLiteral("(1.0")) || angle.contains(QStringLiteral("(0.99")), qPrintable(angle));
    next(w, W::kLateral);
    next(w, W::kDrive);  // skipped
    QCOMPARE(w.context()->state(CalibrationStep::lateral), StepState::skipped);
    next(w, W::kDrive + 1);
    QVERIFY(w.context()->steps().result()->axes_tied);
    QVERIFY(page_text(w.currentPage(), "axes_note").contains(QStringLiteral("c_x = c_y")));
    auto* diffs = w.currentPage()->findChild<QTableWidget*>(QStringLiteral("differences"));
    QCOMPARE(diffs->rowCount(), 4);
    // Mouse 1's θ was moved +0.01 rad in the old file: Δθ ≈ −0.573°.
    QVERIFY2(std::abs(diffs->item(0, 1)->text().toDouble() + 0.01 / kDeg) < 0.05, qPrintable(diffs->item(0, 1)->text()));
    shot(w, "6b-results-vs-previous");
    next(w, W::kSave);
    QCOMPARE(w.currentPage()->findChild<QLineEdit*>(QStringLiteral("save_path"))->text(), file);
    cancel(w);
    QVERIFY(!w.isVisible());
    QCOMPARE(w.context()->steps().step(), CalibrationStep::cancelled);
    QCOMPARE(bytes(file), before);
  }

  // Issue 16: 0.65 m typed after a simulated 0.55 m push. The page warns
  // with the counts' ≈ 0.55 m (udev DPI); Next asks, Enter keeps the page
  // ("Check again"); "Use 0.650 m" goes on, and the solver's warning names
  // the forward push and the ~18 % mismatch.
  void typed_distance_is_cross_checked() {
    W w(simulator_options(path("typed.json").toStdString()));
    w.show();
    next(w, W::kForward);
    record(w, 0.55);
    QCOMPARE(page_text(w.currentPage(), "typed_check"), QString());
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value")), 0.65);
    const QString warning = page_text(w.currentPage(), "typed_check");
    const QRegularExpression said(QStringLiteral("You typed 0.650 m, but the mice counted ≈ 0.5(\\d\\d) m: (\\d+) % more"));
    const auto hit = said.match(warning);
    qInfo("%s", qPrintable(warning));
    QVERIFY2(hit.hasMatch(), qPrintable(warning));
    QVERIFY2(hit.captured(2).toInt() >= 15 && hit.captured(2).toInt() <= 21, qPrintable(warning));  // 0.65/0.55: 18 %, DPI ± 3 %

    auto enter = answer_next_question();
    QTest::mouseClick(w.button(QWizard::NextButton), Qt::LeftButton);
    QCOMPARE(enter->asked, warning);
    QCOMPARE(enter->clicked, QStringLiteral("Check again"));
    QCOMPARE(w.currentId(), int(W::kForward));
    QCOMPARE(w.context()->steps().step(), CalibrationStep::forward);

    auto use = answer_next_question(QStringLiteral("Use 0.650 m"));
    QTest::mouseClick(w.button(QWizard::NextButton), Qt::LeftButton);
    QCOMPARE(use->clicked, QStringLiteral("Use 0.650 m"));
    QCOMPARE(w.currentId(), int(W::kSpin));
    QCOMPARE(w.context()->steps().maneuver(CalibrationStep::forward)->distance_m, 0.65);
    record(w, 1.0);
    skip_to_results(w);
    const auto& issues = w.context()->steps().result()->warnings;
    const auto it = std::find_if(issues.begin(), issues.end(),
                                 [](const CalibrationIssue& i) { return i.code == CalibrationIssueCode::distance_mismatch; });
    QVERIFY(it != issues.end());
    QCOMPARE(it->maneuver, std::optional<ManeuverKind>(ManeuverKind::forward));
    const QString message = QString::fromStdString(it->message);
    const auto pct = QRegularExpression(QStringLiteral("forward push distance typed, 0.650 m, is (\\d+) % more")).match(message);
    qInfo("%s", qPrintable(message));
    QVERIFY2(pct.hasMatch() && pct.captured(1).toInt() >= 15 && pct.captured(1).toInt() <= 21, qPrintable(message));
    QVERIFY2(warnings(w).contains(message), qPrintable(warnings(w).join(QLatin1Char('\n'))));
    cancel(w);
  }

  // The spin's turns against a previous calibration of the same mice: 2
  // typed for 1 turn warns at once and asks at Next.
  void typed_turns_are_cross_checked() {
    const QString previous = path("turns-previous.json");
    QVERIFY(save_calibration(calibration_of(default_simulated_robot()), previous.toStdString()).ok());
    W w(simulator_options(path("turns.json").toStdString(), previous.toStdString()));
    w.show();
    next(w, W::kForward);
    record_push_and_spin(w);
    QCOMPARE(page_text(w.currentPage(), "typed_check"), QString());
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value")), 2.0);
    const QString warning = page_text(w.currentPage(), "typed_check");
    QVERIFY2(warning.contains(QStringLiteral("You typed 2 turns, but the previous calibration of these mice measures 1.0")) ||
                 warning.contains(QStringLiteral("measures 0.99")),
             qPrintable(warning));
    auto enter = answer_next_question();
    QTest::mouseClick(w.button(QWizard::NextButton), Qt::LeftButton);
    QCOMPARE(enter->clicked, QStringLiteral("Check again"));
    QCOMPARE(w.currentId(), int(W::kSpin));
    // Retyped right: no warning, no question.
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value")), 1.0);
    QCOMPARE(page_text(w.currentPage(), "typed_check"), QString());
    next(w, W::kLateral);
    cancel(w);
  }

  // No previous calibration: the turns' check is a ruler. Mouse 1's true
  // distance from the centre typed, 2 turns typed for the 1 simulated: the
  // page warns with ≈ 1 turn, Next asks; retyped 1, it goes on.
  void typed_turns_against_the_ruler() {
    W w(simulator_options(path("ruler.json").toStdString()));
    w.show();
    next(w, W::kForward);
    record_push_and_spin(w);
    auto* turns = w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value"));
    type_into(turns, 2.0);
    QCOMPARE(page_text(w.currentPage(), "typed_check"), QString());  // nothing measured: nothing to compare
    const Vec2 p = default_simulated_robot().mice[0].truth.position_m;
    const double radius_cm = std::round(std::hypot(p.x, p.y) * 1000) / 10;
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("ruler_cm")), radius_cm);
    const QString warning = page_text(w.currentPage(), "typed_check");
    const auto hit = QRegularExpression(QStringLiteral("You typed 2 turns, but mouse 1 slid .* cm from the centre: ≈ (\\d\\.\\d\\d) turns"))
                         .match(warning);
    qInfo("%s", qPrintable(warning));
    QVERIFY2(hit.hasMatch() && std::abs(hit.captured(1).toDouble() - 1.0) < 0.04, qPrintable(warning));
    auto enter = answer_next_question();
    QTest::mouseClick(w.button(QWizard::NextButton), Qt::LeftButton);
    QCOMPARE(enter->clicked, QStringLiteral("Check again"));
    QCOMPARE(w.currentId(), int(W::kSpin));
    type_into(turns, 1.0);
    QCOMPARE(page_text(w.currentPage(), "typed_check"), QString());
    next(w, W::kLateral);
    cancel(w);
  }

  // Cancel, Esc and the window's close button with recorded maneuvers ask
  // first; Keep (the default, Enter) leaves everything as it was, Discard
  // cancels. With nothing recorded Cancel closes at once.
  void cancel_asks_before_discarding_maneuvers() {
    const QString file = path("discard.json");
    {
      W w(simulator_options(file.toStdString()));
      w.show();
      next(w, W::kForward);
      auto none = answer_next_question(QStringLiteral("Keep"));
      click(w.button(QWizard::CancelButton));
      QApplication::processEvents();
      QVERIFY2(none->asked.isEmpty(), qPrintable(none->asked));
      QVERIFY(!w.isVisible());
      delete none->poll;
    }
    W w(simulator_options(file.toStdString()));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    next(w, W::kForward);
    record(w, 0.55);
    auto* box = w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value"));

    auto enter = answer_next_question();  // Enter: the default button
    click(w.button(QWizard::CancelButton));
    QCOMPARE(enter->asked, QStringLiteral("Discard 1 recorded maneuver?"));
    QCOMPARE(enter->clicked, QStringLiteral("Keep"));
    QVERIFY(w.isVisible());

    auto esc = answer_next_question(QStringLiteral("Keep"));
    box->setFocus();
    QTest::keyClick(box, Qt::Key_Escape);  // the user just typed the distance
    QCOMPARE(esc->asked, QStringLiteral("Discard 1 recorded maneuver?"));
    QVERIFY(w.isVisible());

    auto closing = answer_next_question(QStringLiteral("Keep"));
    QVERIFY(!w.close());  // the window's close button
    QCOMPARE(closing->asked, QStringLiteral("Discard 1 recorded maneuver?"));
    QVERIFY(w.isVisible());
    // Kept means kept: the push is still there and the wizard goes on.
    QCOMPARE(w.context()->steps().step(), CalibrationStep::forward);
    QVERIFY(w.context()->steps().has_recording());
    next(w, W::kSpin);
    record(w, 1.0);

    auto discard = answer_next_question(QStringLiteral("Discard"));
    QTest::keyClick(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value")), Qt::Key_Escape);
    QCOMPARE(discard->asked, QStringLiteral("Discard 2 recorded maneuvers?"));
    QCOMPARE(discard->clicked, QStringLiteral("Discard"));
    QVERIFY(!w.isVisible());
    QCOMPARE(w.context()->steps().step(), CalibrationStep::cancelled);
    QVERIFY(!QFileInfo::exists(file));
  }

  // Back to the push, Redo, record again: the push changes, the spin
  // recorded after it is kept as it was, and the spin step needs nothing.
  void redo_replaces_only_that_maneuver() {
    W w(simulator_options(path("redo.json").toStdString()));
    w.show();
    next(w, W::kForward);
    record(w, 0.55);
    const auto push1 = w.context()->steps().maneuver(CalibrationStep::forward)->total;
    next(w, W::kSpin);
    record(w, 1.0);
    const auto spin1 = w.context()->steps().maneuver(CalibrationStep::spin)->total;
    click(w.button(QWizard::BackButton));
    QCOMPARE(w.currentId(), int(W::kForward));
    QCOMPARE(w.context()->steps().step(), CalibrationStep::forward);
    click(button(w.currentPage(), "redo"));
    QCOMPARE(w.context()->state(CalibrationStep::forward), StepState::todo);
    QVERIFY(!w.context()->steps().has_recording());
    QVERIFY(!w.button(QWizard::NextButton)->isEnabled());
    record(w, 0.55);
    const auto push2 = w.context()->steps().maneuver(CalibrationStep::forward)->total;
    QCOMPARE(push2.size(), push1.size());
    bool changed = false;
    for (std::size_t i = 0; i < push1.size(); ++i) changed |= push1[i].dx != push2[i].dx || push1[i].dy != push2[i].dy;
    QVERIFY2(changed, "the redone push must be a new recording (another simulator seed)");
    next(w, W::kSpin);
    QCOMPARE(w.context()->state(CalibrationStep::spin), StepState::done);
    const auto spin2 = w.context()->steps().maneuver(CalibrationStep::spin)->total;
    for (std::size_t i = 0; i < spin1.size(); ++i) QVERIFY(spin1[i].dx == spin2[i].dx && spin1[i].dy == spin2[i].dy);
    skip_to_results(w);  // the kept spin is accepted as it is
    QVERIFY(w.context()->steps().result().has_value());
    cancel(w);
  }

  // Two of the four mice: the Mice page and the solver both warn.
  void two_mice_warning() {
    W w(simulator_options(path("two.json").toStdString()));
    w.show();
    auto* table = w.currentPage()->findChild<QTableWidget*>(QStringLiteral("mice_table"));
    // What a click on the "Use" check box does.
    table->item(2, 0)->setCheckState(Qt::Unchecked);
    table->item(3, 0)->setCheckState(Qt::Unchecked);
    QVERIFY2(page_text(w.currentPage(), "mice_hint").contains(QStringLiteral("2 mice")),
             qPrintable(page_text(w.currentPage(), "mice_hint")));
    shot(w, "1b-two-mice");
    next(w, W::kForward);
    QCOMPARE(w.context()->steps().chosen().size(), std::size_t(2));
    record_push_and_spin(w);
    skip_to_results(w);
    const QStringList list = warnings(w);
    QVERIFY2(list.filter(QStringLiteral("2 mice")).size() == 1, qPrintable(list.join(QStringLiteral("\n"))));
    QCOMPARE(w.currentPage()->findChild<QTableWidget*>(QStringLiteral("results_table"))->rowCount(), 2);
    cancel(w);
  }

  // Back while a (paced, real-time) simulated push is being recorded: the
  // recording is abandoned, nothing of it is kept, nothing keeps running.
  void back_during_a_recording_abandons_it() {
    CalibrationOptions o = simulator_options(path("back.json").toStdString());
    o.simulator_speed = 1.0;  // a 6 s push: still running when Back is pressed
    W w(std::move(o));
    w.show();
    next(w, W::kForward);
    click(button(w.currentPage(), "record"));
    QVERIFY(w.context()->busy());
    QCOMPARE(w.context()->state(CalibrationStep::forward), StepState::in_progress);
    click(w.button(QWizard::BackButton));
    QCOMPARE(w.currentId(), int(W::kMice));
    QVERIFY(!w.context()->busy());
    QCOMPARE(w.context()->state(CalibrationStep::forward), StepState::todo);
    QTest::qWait(5 * FrameFeed::kTickMs);  // a feed left running would push or end now
    QVERIFY(!w.context()->steps().maneuver(CalibrationStep::forward).has_value());
    next(w, W::kForward);
    QVERIFY(!w.button(QWizard::NextButton)->isEnabled());
    cancel(w);
  }

  // A mouse that sends nothing (every report lost, as a lifted mouse): the
  // push page warns naming it and the step needs a redo.
  void silent_mouse_is_flagged() {
    CalibrationOptions o = simulator_options(path("silent.json").toStdString());
    o.robot.mice[2].dropout_probability = 0.999;  // the simulator refuses 1; 0.1 % of its counts arrive
    W w(std::move(o));
    w.show();
    next(w, W::kForward);
    click(button(w.currentPage(), "record"));
    QTRY_COMPARE(w.context()->state(CalibrationStep::forward), StepState::needs_redo);
    const QString warning = page_text(w.currentPage(), "silent_warning");
    QVERIFY2(warning.contains(QStringLiteral("Mouse 3 sends nothing")), qPrintable(warning + QStringLiteral(" / ") + w.context()->note(CalibrationStep::forward)));
    QCOMPARE(w.stepPanel()->stateOf(CalibrationStep::forward), StepState::needs_redo);
    cancel(w);
  }

  // A mouse that lifted off during the push (issue 17, item 3): the push
  // page marks the step "needs redo" at once, naming the mouse and the
  // moment, with Redo enabled; Redo discards the recording.
  void lifted_mouse_needs_redo() {
    CalibrationOptions o = simulator_options(path("lifted.json").toStdString());
    o.robot.mice[1].lift_offs = {LiftOff{3.0, 0.3}};  // stream clock: the push moves from 1.2 s to ~7 s
    W w(std::move(o));
    w.show();
    next(w, W::kForward);
    record(w, 0.55, StepState::needs_redo);
    const QString state = page_text(w.currentPage(), "state");
    QVERIFY2(state.contains(QStringLiteral("needs redo")) &&
                 state.contains(QStringLiteral("mouse 2 (sim-2) lifted off at 1.")) &&
                 state.contains(QStringLiteral("s into the forward push")),
             qPrintable(state));
    const QString message = page_text(w.currentPage(), "message");
    QVERIFY2(message.contains(QStringLiteral("Redo this step")) && message.contains(QStringLiteral("mount height")),
             qPrintable(message));
    QCOMPARE(w.stepPanel()->stateOf(CalibrationStep::forward), StepState::needs_redo);
    const auto cause = w.context()->cause(CalibrationStep::forward);
    QVERIFY(cause && cause->code == CalibrationIssueCode::lifted_mouse && cause->mouse == std::size_t(1));
    QVERIFY(button(w.currentPage(), "redo")->isEnabled());
    click(button(w.currentPage(), "redo"));
    QCOMPARE(w.context()->state(CalibrationStep::forward), StepState::todo);
    QVERIFY(!w.context()->steps().has_recording());
    cancel(w);
  }

  // A push faster than mouse 1 tracks (0.05 m/s; pushed at 0.1 m/s), as
  // the surface's previous calibration says: the push page needs a redo,
  // naming the mouse, its limit and what to do.
  void too_fast_mouse_needs_redo() {
    CalibrationOptions probe = simulator_options(path("unused.json").toStdString());
    Calibration previous = calibration_of(probe.robot);
    previous.mice[0].max_speed_mps = 0.05;
    QVERIFY(save_calibration(previous, path("slow-sensor.json").toStdString()).ok());
    CalibrationOptions o = simulator_options(path("too-fast.json").toStdString(), path("slow-sensor.json").toStdString());
    o.robot.mice[0].max_speed_mps = 0.05;
    W w(std::move(o));
    w.show();
    next(w, W::kForward);
    record(w, 0.55, StepState::needs_redo);
    const QString state = page_text(w.currentPage(), "state");
    QVERIFY2(state.contains(QStringLiteral("mouse 1 (sim-1) lost track at")) &&
                 state.contains(QStringLiteral("above its tracking limit of 0.05 m/s")) &&
                 state.contains(QStringLiteral("drive slower (below 0.05 m/s)")),
             qPrintable(state));
    const auto cause = w.context()->cause(CalibrationStep::forward);
    QVERIFY(cause && cause->code == CalibrationIssueCode::over_speed_mouse && cause->mouse == std::size_t(0));
    QVERIFY(button(w.currentPage(), "redo")->isEnabled());
    cancel(w);
  }

  // A mouse lifting off in the free drive only (at 9 s: after the push, the
  // half-turn spin and the lateral push have ended): the drive page needs a
  // redo; going on anyway, the solve does not use the drive — its residual
  // reads "not used", the warning names the mouse — and still calibrates.
  void lifted_drive_is_not_used() {
    CalibrationOptions o = simulator_options(path("lifted-drive.json").toStdString());
    o.robot.mice[3].lift_offs = {LiftOff{9.0, 0.3}};
    W w(std::move(o));
    w.show();
    next(w, W::kForward);
    record(w, 0.55);
    next(w, W::kSpin);
    record(w, 0.5);
    next(w, W::kLateral);
    record(w, 0.55);
    next(w, W::kDrive);
    record(w, 0.0, StepState::needs_redo);
    QVERIFY2(page_text(w.currentPage(), "state").contains(QStringLiteral("mouse 4 (sim-4) lifted off at")),
             qPrintable(page_text(w.currentPage(), "state")));
    QVERIFY(button(w.currentPage(), "redo")->isEnabled());
    next(w, W::kResults);
    QVERIFY(w.context()->steps().result().has_value());
    const auto& result = *w.context()->steps().result();
    QCOMPARE(result.residuals.size(), std::size_t(4));
    QVERIFY(!result.residuals[3].used);  // forward, spin, lateral, drive
    QVERIFY(result.residuals[0].used && result.residuals[1].used && result.residuals[2].used);
    auto* residuals = w.currentPage()->findChild<QListWidget*>(QStringLiteral("residuals"));
    QVERIFY(residuals);
    QVERIFY2(residuals->item(3)->text().contains(QStringLiteral("not used")), qPrintable(residuals->item(3)->text()));
    const QStringList list = warnings(w);
    QVERIFY2(list.filter(QStringLiteral("mouse 4 (sim-4) lifted off at")).size() == 1 &&
                 list.filter(QStringLiteral("this free drive is not used")).size() == 1,
             qPrintable(list.join(QLatin1Char('\n'))));
    QCOMPARE(w.stepPanel()->stateOf(CalibrationStep::drive), StepState::needs_redo);
    cancel(w);
  }

  // Live origin: frames come from the live source on the wizard's timer; a
  // moving mouse lights up on the Mice page; Start … Stop records the push.
  void live_mice_push() {
    auto fake = std::make_unique<FakeLiveSource>();
    FakeLiveSource* live = fake.get();
    CalibrationOptions o;
    o.origin = WizardOrigin::live;
    o.live = std::move(fake);
    o.save_path = path("live.json").toStdString();
    W w(std::move(o));
    w.show();
    QCOMPARE(w.page(W::kMice)->findChild<QTableWidget*>(QStringLiteral("mice_table"))->rowCount(), 4);
    QTRY_VERIFY(w.context()->movedRecently(0));  // the push is under way: mouse 1 "wiggles"
    next(w, W::kForward);
    auto* record = button(w.currentPage(), "record");
    QCOMPARE(record->text(), QStringLiteral("Start recording"));
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value")), 0.55);
    click(record);
    QCOMPARE(w.context()->state(CalibrationStep::forward), StepState::in_progress);
    QCOMPARE(record->text(), QStringLiteral("Stop recording"));
    QVERIFY(!w.button(QWizard::NextButton)->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(live->drained(), 20000);
    QTest::qWait(2 * FrameFeed::kTickMs);  // the last batch drained
    click(record);
    QCOMPARE(w.context()->state(CalibrationStep::forward), StepState::done);
    // Recording started after part of the push (mouse 1 moved on the Mice
    // page already), so less than 0.55 m was seen — but the push went on
    // long enough to be seen, and straight.
    const auto l = w.context()->lastLive(CalibrationStep::forward);
    QVERIFY(l && l->frames > 100);
    QVERIFY2(l->distance_m > 0.05 && l->distance_m < 0.55 * 1.03, qPrintable(QString::number(l->distance_m)));
    QVERIFY2(l->straightness > 0.99, qPrintable(QString::number(l->straightness)));
    QVERIFY(w.button(QWizard::NextButton)->isEnabled());
    cancel(w);
  }

  // Recordings origin: the mice listed from one file, each step replayed
  // from its own file chosen in the file dialog (answered as a user would);
  // the result equals `odomice calibrate` on the same files (same frames,
  // same solver: within 1e-12 of each parameter's scale).
  void recordings_one_file_per_step() {
    const QString fwd = path("rec-forward.yaml"), spin = path("rec-spin.yaml");
    QVERIFY(gui_test::write_simulated_recording(fwd.toStdString(), Scenario::forward, 11));
    QVERIFY(gui_test::write_simulated_recording(spin.toStdString(), Scenario::spin, 12));
    CalibrationOptions o;
    o.origin = WizardOrigin::recordings;
    o.simulator_speed = 0.0;
    o.save_path = path("rec.json").toStdString();
    W w(std::move(o));
    w.show();
    QVERIFY(!w.button(QWizard::NextButton)->isEnabled());  // no mice before a recording is listed
    auto answer_file = [](const QString& file) {
      return [file](QWidget* dialog) {
        auto* d = qobject_cast<QFileDialog*>(dialog);
        QVERIFY(d);
        d->setDirectory(QFileInfo(file).absolutePath());
        d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))->setText(QFileInfo(file).fileName());
        static_cast<QDialog*>(d)->accept();
      };
    };
    gui_test::ModalAnswers answers({answer_file(fwd), answer_file(fwd), answer_file(spin)});
    click(button(w.currentPage(), "list_from_recording"));
    QTRY_COMPARE(w.page(W::kMice)->findChild<QTableWidget*>(QStringLiteral("mice_table"))->rowCount(), 4);
    next(w, W::kForward);
    click(button(w.currentPage(), "record"));
    QTRY_COMPARE(w.context()->state(CalibrationStep::forward), StepState::done);
    next(w, W::kSpin);
    click(button(w.currentPage(), "record"));
    QTRY_COMPARE(w.context()->state(CalibrationStep::spin), StepState::done);
    QCOMPARE(answers.answered(), 3);
    skip_to_results(w);
    QVERIFY(w.context()->steps().result().has_value());
    // The same maneuvers read in batch, as `odomice calibrate` does.
    const auto devices = w.context()->steps().devices();
    std::vector<int> map{0, 1, 2, 3};
    CalibrationInput in;
    for (const DeviceInfo& d : devices) {
      in.mice.push_back(DeviceRef{d.port, d.name, d.node});
      in.mouse_dpi.push_back(d.mouse_dpi);
    }
    for (const auto& [file, kind, value] : {std::tuple{fwd, ManeuverKind::forward, 0.55}, std::tuple{spin, ManeuverKind::spin, 1.0}}) {
      auto src = open_recording(file.toStdString());
      QVERIFY(src.ok());
      auto m = record_maneuver(**src, map, 4, kind, value, kind == ManeuverKind::forward ? "forward push" : "spin");
      QVERIFY(m.ok());
      in.maneuvers.push_back(*m);
    }
    auto batch = solve_calibration(in);
    QVERIFY(batch.ok());
    const auto& mine = w.context()->steps().result()->calibration.mice;
    for (std::size_t i = 0; i < 4; ++i) {
      QVERIFY(std::abs(mine[i].theta_rad - batch->calibration.mice[i].theta_rad) < 1e-12);
      QVERIFY(std::abs(mine[i].position_m.x - batch->calibration.mice[i].position_m.x) < 1e-12);
      QVERIFY(std::abs(mine[i].counts_per_m.y / batch->calibration.mice[i].counts_per_m.y - 1) < 1e-12);
    }
    cancel(w);
  }

  // The main window's Calibration menu opens the wizard on its source (the
  // simulator), and lists the surface saved above.
  void main_window_opens_the_wizard() {
    TrackingSession session;
    MainWindow window(&session);
    QAction* calibrate = window.findChild<QAction*>(QStringLiteral("action_calibrate"));
    QVERIFY(calibrate);
    calibrate->trigger();
    auto* wizard = window.findChild<CalibrationWizard*>();
    QVERIFY(wizard);
    QTRY_VERIFY(wizard->isVisible());
    QCOMPARE(wizard->context()->origin(), WizardOrigin::simulator);
    wizard->reject();
    auto* surfaces = window.findChild<QMenu*>(QStringLiteral("surface_menu"));
    QVERIFY(surfaces);
    QMetaObject::invokeMethod(surfaces, "aboutToShow");
    QStringList titles;
    for (QAction* a : surfaces->actions()) titles << a->text();
    QVERIFY2(titles.filter(QStringLiteral("test table")).size() == 1, qPrintable(titles.join(QStringLiteral("; "))));
  }
};

QTEST_MAIN(TestCalibrationWizard)
#include "tst_calibration_wizard.moc"
