// SPDX-License-Identifier: GPL-3.0-or-later
// What the calibration wizard tells a first-time user when it cannot give a
// number, driven as a user drives it (offscreen, the simulator at full speed):
//  - a solve that fails marks Results (and the maneuver it names) "needs
//    redo" with the solver's error, says which maneuver to redo and goes
//    back to it; redoing it there gives a calibration;
//  - the spin page without any calibration of these mice says why it shows
//    no angle and to rely on the laser mark, and afterwards the distances
//    from the centre that N implies, for a ruler check;
//  - the UMBmark page says its pre-filled end is the simulator's truth, and
//    a value typed over it is what is kept;
//  - which step a solver warning or error marks "needs redo" follows from
//    its code and maneuver (adviceFor takes no text): a reworded message,
//    even one naming another step, changes nothing.
// Truth: the solver's own error text and issue codes, the simulator's true
// mice and run ends.
#include <QLineEdit>
#include <QListWidget>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include "calibration_wizard/issue_advice.hpp"
#include "calibration_wizard/step_panel.hpp"
#include "calibration_wizard/umbmark_page.hpp"
#include "odomice/umbmark.hpp"
#include "wizard_test_support.hpp"

using namespace odomice;
using namespace odomice::ui;
using namespace odomice::wizard_test;

Q_DECLARE_METATYPE(odomice::CalibrationIssueCode)
Q_DECLARE_METATYPE(odomice::ui::IssueRemedy)

class TestWizardGuidance : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)).toStdString(); }

 private slots:
  void failed_solve_needs_redo_data() {
    QTest::addColumn<bool>("silent_mouse");
    QTest::addColumn<double>("distance_m");
    QTest::addColumn<QString>("error");  // what the solver's message says
    QTest::addColumn<QString>("instruction");  // what the page tells the user to do
    // A lifted mouse (0.1 % of its reports arrive) the user went past; a
    // 0.55 m push whose measured distance was then typed as 0 m (the
    // simulator performs the distance in the box, so it is typed after).
    // Both are the forward push's fault.
    QTest::newRow("silent mouse") << true << 0.55 << QStringLiteral("mouse 3 (sim-3) sent (almost) no counts")
                                  << QStringLiteral("Redo the forward push");
    QTest::newRow("zero distance") << false << 0.0 << QStringLiteral("measured distance must be finite and non-zero")
                                   << QStringLiteral("Correct the forward push's measured value");
  }
  void failed_solve_needs_redo() {
    QFETCH(bool, silent_mouse);
    QFETCH(double, distance_m);
    QFETCH(QString, error);
    QFETCH(QString, instruction);
    CalibrationOptions o = simulator_options(path("failed.json"));
    if (silent_mouse) o.robot.mice[2].dropout_probability = 0.999;
    W w(std::move(o));
    w.show();
    next(w, W::kForward);
    record(w, 0.55, silent_mouse ? StepState::needs_redo : StepState::done);
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value")), distance_m);
    QCOMPARE(w.context()->steps().maneuver(CalibrationStep::forward)->distance_m, distance_m);
    next(w, W::kSpin);
    record(w, 1.0, silent_mouse ? StepState::needs_redo : StepState::done);  // mouse 3 silent here too
    skip_to_results(w);

    StepPanel* panel = w.stepPanel();
    QVERIFY(!w.context()->steps().result());
    QCOMPARE(panel->stateOf(CalibrationStep::review), StepState::needs_redo);
    QVERIFY2(panel->noteOf(CalibrationStep::review).contains(error), qPrintable(panel->noteOf(CalibrationStep::review)));
    // The push needs a redo: for the silent mouse its recording said so
    // already (and keeps saying what it showed), else the solver's error.
    QCOMPARE(panel->stateOf(CalibrationStep::forward), StepState::needs_redo);
    const QString push_note = panel->noteOf(CalibrationStep::forward);
    QVERIFY2(push_note.contains(silent_mouse ? QStringLiteral("mouse 3 was silent") : error), qPrintable(push_note));
    const QString message = page_text(w.currentPage(), "solve_error");
    QVERIFY2(message.contains(error) && message.contains(instruction), qPrintable(message));
    QVERIFY(!w.button(QWizard::NextButton)->isEnabled());
    if (silent_mouse) shot(w, "6c-results-solve-failed");

    // The button goes back to the push; there it says what is wrong.
    QPushButton* go = button(w.currentPage(), "go_redo");
    QVERIFY(go && go->isVisible());
    QCOMPARE(go->text(), QStringLiteral("Go back to the forward push"));
    click(go);
    QCOMPARE(w.currentId(), int(W::kForward));
    QCOMPARE(w.context()->steps().step(), CalibrationStep::forward);
    QVERIFY2(page_text(w.currentPage(), "state").contains(QStringLiteral("needs redo")),
             qPrintable(page_text(w.currentPage(), "state")));
    if (silent_mouse) {
      cancel(w);
      return;  // a simulated mouse stays lifted; the recovery is shown with the distance
    }
    // Type the measured 0.55 m over the 0: the same recording takes it
    // (a tape measure reads after the push), no new push needed.
    const auto counts = w.context()->steps().maneuver(CalibrationStep::forward)->total;
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value")), 0.55);
    QCOMPARE(w.context()->steps().maneuver(CalibrationStep::forward)->distance_m, 0.55);
    QCOMPARE(w.context()->steps().maneuver(CalibrationStep::forward)->total[0].dx, counts[0].dx);
    QCOMPARE(panel->stateOf(CalibrationStep::forward), StepState::done);
    next(w, W::kSpin);
    skip_to_results(w);
    QVERIFY(w.context()->steps().result().has_value());
    QCOMPARE(panel->stateOf(CalibrationStep::review), StepState::done);
    QVERIFY2(page_text(w.currentPage(), "solve_error").isEmpty(), qPrintable(page_text(w.currentPage(), "solve_error")));
    QVERIFY(!button(w.currentPage(), "go_redo")->isVisible());
    cancel(w);
  }

  // No calibration of these mice: no angle, and the page says why and what
  // to rely on — before, during (same label) and after the spin. After it,
  // each mouse's distance from the centre as N implies it: path / (2πN)
  // with nominal (udev DPI) resolutions. The simulator's DPIs are within
  // 3 % of its true resolutions (the push's raw distance: within 3 % of
  // 0.55 m, tst_calibration_wizard), so 5 %; a wrong N would be a factor.
  void spin_without_calibration_explains_the_angle() {
    W w(simulator_options(path("spin.json")));
    w.show();
    next(w, W::kForward);
    record(w, 0.55);
    next(w, W::kSpin);
    const QString before = page_text(w.currentPage(), "angle");
    QVERIFY2(before.contains(QStringLiteral("not measurable yet")) && before.contains(QStringLiteral("laser spot")),
             qPrintable(before));
    record(w, 2.0);
    QCOMPARE(page_text(w.currentPage(), "angle"), before);
    const QString check = page_text(w.currentPage(), "turns_check");
    QVERIFY2(check.contains(QStringLiteral("N = 2")), qPrintable(check));
    const Calibration truth = calibration_of(default_simulated_robot());
    QRegularExpression radius(QStringLiteral("(\\d): (\\d+\\.\\d) cm"));
    int seen = 0;
    for (auto it = radius.globalMatch(check); it.hasNext(); ++seen) {
      const auto m = it.next();
      const std::size_t i = m.captured(1).toUInt() - 1;
      QVERIFY(i < truth.mice.size());
      const double r_true_cm = std::hypot(truth.mice[i].position_m.x, truth.mice[i].position_m.y) * 100;
      const double r_cm = m.captured(2).toDouble();
      QVERIFY2(std::abs(r_cm / r_true_cm - 1) < 0.05,
               qPrintable(QStringLiteral("mouse %1: %2 cm, true %3 cm").arg(i + 1).arg(r_cm).arg(r_true_cm)));
    }
    QCOMPARE(seen, int(truth.mice.size()));
    // Each mouse's path is shown too: two turns at radius r are 4πr.
    QVERIFY2(page_text(w.currentPage(), "mouse_paths").contains(QStringLiteral("4: ")),
             qPrintable(page_text(w.currentPage(), "mouse_paths")));
    shot(w, "3b-spin-no-previous");
    cancel(w);
  }

  // The step (and so the page) each issue belongs to and what it asks,
  // from the code and the maneuver only: adviceFor has no text to look at.
  void issue_advice_data() {
    QTest::addColumn<CalibrationIssueCode>("code");
    QTest::addColumn<int>("maneuver");  // ManeuverKind, -1 for none
    QTest::addColumn<int>("page");      // the page it belongs to, -1 for none
    QTest::addColumn<IssueRemedy>("remedy");
    using C = CalibrationIssueCode;
    using R = IssueRemedy;
    const int none = -1, forward = int(ManeuverKind::forward), lateral = int(ManeuverKind::lateral),
              spin = int(ManeuverKind::spin), drive = int(ManeuverKind::drive);
    QTest::newRow("crooked push") << C::crooked_push << forward << int(W::kForward) << R::record_again;
    QTest::newRow("crooked lateral") << C::crooked_push << lateral << int(W::kLateral) << R::record_again;
    QTest::newRow("silent in drive") << C::silent_mouse << drive << int(W::kDrive) << R::record_again;
    QTest::newRow("still in spin") << C::mouse_at_spin_centre << spin << int(W::kSpin) << R::record_again;
    QTest::newRow("wrong number of turns") << C::spin_turns_mismatch << spin << int(W::kSpin) << R::correct_value;
    QTest::newRow("wrong push distance") << C::dpi_mismatch << forward << int(W::kForward) << R::correct_value;
    QTest::newRow("typed lateral distance") << C::distance_mismatch << lateral << int(W::kLateral) << R::correct_value;
    QTest::newRow("no lateral push") << C::axes_tied << lateral << int(W::kLateral) << R::none;
    QTest::newRow("2 mice") << C::two_mice << none << int(W::kMice) << R::none;
    QTest::newRow("undetermined") << C::undetermined << none << -1 << R::none;
    QTest::newRow("zero lateral distance") << C::bad_distance << lateral << int(W::kLateral) << R::correct_value;
    QTest::newRow("zero turns") << C::bad_turns << spin << int(W::kSpin) << R::correct_value;
    QTest::newRow("silent in forward") << C::silent_in_forward << forward << int(W::kForward) << R::record_again;
    QTest::newRow("no mice") << C::no_mice << none << int(W::kMice) << R::none;
  }
  void issue_advice() {
    QFETCH(CalibrationIssueCode, code);
    QFETCH(int, maneuver);
    QFETCH(int, page);
    QFETCH(IssueRemedy, remedy);
    const std::optional<ManeuverKind> kind =
        maneuver < 0 ? std::nullopt : std::optional<ManeuverKind>(static_cast<ManeuverKind>(maneuver));
    const IssueAdvice advice = adviceFor(code, kind);
    QCOMPARE(advice.step ? W::pageOf(*advice.step) : -1, page);
    QCOMPARE(advice.remedy, remedy);
    QCOMPARE(advice.needsRedo(), remedy != IssueRemedy::none);
    if (advice.step) QCOMPARE(W::stepOf(page), *advice.step);  // the one map, both ways
  }

  // A solve error marks the step its code and maneuver name, whatever its
  // text says: here a message that names the forward push, on an issue of
  // the spin's turns. Without an issue no maneuver is blamed, only Results.
  void solve_error_step_comes_from_the_code() {
    W w(simulator_options(path("reworded.json")));
    w.show();
    next(w, W::kForward);
    record_push_and_spin(w);
    CalibrationContext* c = w.context();
    const QString text = QStringLiteral("forward push: a reworded message naming another step");
    const auto step =
        c->markSolveError(text, CalibrationIssue{CalibrationIssueCode::bad_turns, ManeuverKind::spin, text.toStdString()});
    QVERIFY(step == CalibrationStep::spin);
    QCOMPARE(w.stepPanel()->stateOf(CalibrationStep::spin), StepState::needs_redo);
    QCOMPARE(w.stepPanel()->stateOf(CalibrationStep::forward), StepState::done);
    QCOMPARE(w.stepPanel()->stateOf(CalibrationStep::review), StepState::needs_redo);
    QVERIFY(c->cause(CalibrationStep::spin) && c->cause(CalibrationStep::spin)->code == CalibrationIssueCode::bad_turns);
    c->setState(CalibrationStep::spin, StepState::done);
    QVERIFY(!c->markSolveError(QStringLiteral("spin: the number of turns must be finite and non-zero"), std::nullopt));
    QCOMPARE(w.stepPanel()->stateOf(CalibrationStep::spin), StepState::done);
    cancel(w);
  }

  // A warning on a good solve marks the page it belongs to by its code: a
  // 0.55 m push typed as 0.055 m (used anyway when Next asks) gives
  // resolutions 10x udev's DPI: distance_mismatch on the forward push marks
  // it, dpi_mismatch (the message starts with the mouse, not the step) is
  // listed too. Retyping the distance there is enough: no new recording.
  void warning_marks_its_page_by_code() {
    W w(simulator_options(path("typo.json")));
    w.show();
    next(w, W::kForward);
    record(w, 0.55);
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value")), 0.055);
    auto use = answer_next_question(QStringLiteral("Use 0.055 m"));
    next(w, W::kSpin);
    QCOMPARE(use->clicked, QStringLiteral("Use 0.055 m"));
    record(w, 1.0);
    skip_to_results(w);
    QVERIFY(w.context()->steps().result().has_value());
    StepPanel* panel = w.stepPanel();
    QCOMPARE(panel->stateOf(CalibrationStep::review), StepState::done);
    QCOMPARE(panel->stateOf(CalibrationStep::forward), StepState::needs_redo);
    QCOMPARE(panel->stateOf(CalibrationStep::spin), StepState::done);
    QVERIFY2(panel->noteOf(CalibrationStep::forward).contains(QStringLiteral("MOUSE_DPI")),
             qPrintable(panel->noteOf(CalibrationStep::forward)));
    QCOMPARE(w.context()->cause(CalibrationStep::forward)->code, CalibrationIssueCode::distance_mismatch);
    auto* list = w.currentPage()->findChild<QListWidget*>(QStringLiteral("warnings"));
    QVERIFY(list);
    bool listed = false;
    for (int i = 0; i < list->count(); ++i)
      listed |= list->item(i)->data(Qt::UserRole).toString() == QStringLiteral("dpi_mismatch");
    QVERIFY(listed);

    while (w.currentId() > W::kForward) w.back();
    QCOMPARE(w.context()->steps().step(), CalibrationStep::forward);
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("value")), 0.55);
    QCOMPARE(panel->stateOf(CalibrationStep::forward), StepState::done);
    next(w, W::kSpin);
    skip_to_results(w);
    QVERIFY(w.context()->steps().result().has_value());
    QCOMPARE(panel->stateOf(CalibrationStep::forward), StepState::done);
    for (const CalibrationIssue& issue : w.context()->steps().result()->warnings)
      QVERIFY2(issue.code != CalibrationIssueCode::dpi_mismatch && issue.code != CalibrationIssueCode::distance_mismatch,
               issue.message.c_str());
    cancel(w);
  }

  // UMBmark on the simulator: the measured end is pre-filled with the
  // simulator's true end and the page says so; a user who types over it
  // keeps what was typed (in the saved file too).
  void umbmark_prefill_is_the_truth_and_overwritable() {
    const std::string file = path("umb.json");
    W w(simulator_options(file));
    w.show();
    next(w, W::kForward);
    record_push_and_spin(w);
    skip_to_results(w);
    next(w, W::kSave);
    type_into(w.currentPage()->findChild<QLineEdit*>(QStringLiteral("surface")), QStringLiteral("umbmark table"));
    next(w, W::kExport);
    QCOMPARE(w.button(QWizard::CancelButton)->text(), QStringLiteral("Close"));  // saved: leaving loses nothing
    next(w, W::kUmbmark);
    type_into(w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("umbmark_side")), 0.5);
    click(button(w.currentPage(), "umbmark_cw"));  // a clockwise run, its truth kept as measured
    QTRY_VERIFY(button(w.currentPage(), "umbmark_add")->isEnabled());
    click(button(w.currentPage(), "umbmark_add"));
    click(button(w.currentPage(), "umbmark_ccw"));
    QTRY_VERIFY(button(w.currentPage(), "umbmark_add")->isEnabled());
    const QString note = page_text(w.currentPage(), "umbmark_truth_note");
    QVERIFY2(note.contains(QStringLiteral("simulator's true end")) && note.contains(QStringLiteral("overwrite")),
             qPrintable(note));
    shot(w, "9b-umbmark-simulator-truth");
    auto* x = w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("measured_x"));
    auto* y = w.currentPage()->findChild<QDoubleSpinBox*>(QStringLiteral("measured_y"));
    // A closed square: the truth ends at the start (within float rounding).
    QVERIFY2(std::abs(x->value()) < 0.1 && std::abs(y->value()) < 0.1,
             qPrintable(QStringLiteral("(%1, %2)").arg(x->value()).arg(y->value())));
    type_into(x, 12.5);
    type_into(y, -3.0);
    click(button(w.currentPage(), "umbmark_add"));
    QVERIFY(page_text(w.currentPage(), "umbmark_truth_note").isEmpty());  // said of the pending run only
    auto saved = load_calibration(file);
    QVERIFY(saved.ok());
    auto kept = umbmark_of(*saved);
    QVERIFY(kept.ok() && kept->has_value());
    QCOMPARE((*kept)->runs.size(), std::size_t(2));
    QVERIFY(std::hypot((*kept)->runs[0].measured_end_m.x, (*kept)->runs[0].measured_end_m.y) < 1e-4);
    QCOMPARE((*kept)->runs[1].measured_end_m.x, 0.0125);
    QCOMPARE((*kept)->runs[1].measured_end_m.y, -0.003);
    // The typed end is what the error is taken against: odometry − 12.5 mm.
    QCOMPARE((*kept)->error_m[1].x, (*kept)->runs[1].estimated_end_m.x - 0.0125);
    click(w.button(QWizard::FinishButton));
  }
};

QTEST_MAIN(TestWizardGuidance)
#include "tst_wizard_guidance.moc"
