// SPDX-License-Identifier: GPL-3.0-or-later
// What the calibration-wizard tests share: a wizard on the simulator at
// full speed, and a user's actions on it (clicks, typed values, Next, a
// recorded maneuver) — each a QTest step that fails the test where it stops.
#pragma once

#include <QAbstractButton>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QTest>
#include <QTimer>

#include <memory>
#include <string>

#include "calibration_wizard/calibration_wizard.hpp"
#include "calibration_wizard/maneuver_page.hpp"
#include "odomice/calibration_file.hpp"

namespace odomice::wizard_test {

using W = ui::CalibrationWizard;

inline ui::CalibrationOptions simulator_options(const std::string& save_path, const std::string& previous_path = {}) {
  ui::CalibrationOptions o;
  o.origin = ui::WizardOrigin::simulator;
  o.robot = default_simulated_robot();
  o.simulator_speed = 0.0;  // every maneuver at once: the test waits on states, not on time
  o.save_path = save_path;
  if (!previous_path.empty()) {
    auto cal = load_calibration(previous_path);
    if (cal) o.previous = *cal;
    o.previous_path = previous_path;
  }
  return o;
}

inline QPushButton* button(QWidget* w, const char* name) {
  return w->findChild<QPushButton*>(QString::fromLatin1(name));
}

inline void click(QAbstractButton* b) {
  QVERIFY(b);
  QVERIFY2(b->isEnabled(), qPrintable(b->text()));
  QTest::mouseClick(b, Qt::LeftButton);
}

// Types a value into a spin box like a user: select all, type, Tab.
inline void type_into(QDoubleSpinBox* box, double value) {
  QVERIFY(box);
  box->setFocus();
  box->selectAll();
  QTest::keyClicks(box, QString::number(value, 'f', box->decimals()));
  QTest::keyClick(box, Qt::Key_Tab);
  QCOMPARE(box->value(), value);
}

// Types a text into a line edit like a user: select all, type.
inline void type_into(QLineEdit* edit, const QString& text) {
  QVERIFY(edit);
  edit->setFocus();
  edit->selectAll();
  QTest::keyClicks(edit, text);
}

// Answers the next QMessageBox (modal: its exec() runs before the test
// could click) with the button labelled `button`, or with Enter — its
// default button — when `button` is empty. The result holds what it asked
// and what was clicked (both empty while nothing was asked).
struct Answered {
  QString asked, clicked;
  QPointer<QTimer> poll;  // still polling while nothing was asked: delete it to stop
};
inline std::shared_ptr<Answered> answer_next_question(const QString& button = {}) {
  auto result = std::make_shared<Answered>();
  auto* poll = new QTimer(qApp);
  result->poll = poll;
  poll->setInterval(10);
  QObject::connect(poll, &QTimer::timeout, poll, [poll, result, button] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || !box->isVisible()) return;
    poll->stop();
    poll->deleteLater();
    result->asked = box->text();
    if (button.isEmpty()) {
      result->clicked = box->defaultButton() ? box->defaultButton()->text() : QStringLiteral("<no default>");
      QTest::keyClick(box, Qt::Key_Return);
      return;
    }
    for (QAbstractButton* b : box->buttons())
      if (b->text() == button) {
        result->clicked = b->text();
        QTest::mouseClick(b, Qt::LeftButton);
        return;
      }
    box->done(QMessageBox::Cancel);  // no such button: the test's comparison of `clicked` fails
  });
  poll->start();
  return result;
}

// Cancel, answering "Discard" when the wizard asks (it holds recordings).
inline void cancel(W& w) {
  const bool asks = w.context()->unsavedManeuvers() > 0;
  auto answer = asks ? answer_next_question(QStringLiteral("Discard")) : nullptr;
  click(w.button(QWizard::CancelButton));
  if (answer) QCOMPARE(answer->clicked, QStringLiteral("Discard"));
}

inline void next(W& w, int expected_id) {
  QAbstractButton* b = w.button(w.currentPage()->isCommitPage() ? QWizard::CommitButton : QWizard::NextButton);
  QTRY_VERIFY2(b->isEnabled(), qPrintable(QStringLiteral("Next disabled on page %1").arg(w.currentId())));
  QTest::mouseClick(b, Qt::LeftButton);
  QCOMPARE(w.currentId(), expected_id);
}

// On a maneuver page: type the measured value, press the simulate button,
// wait for the step to end in `expected`.
inline void record(W& w, double value, ui::StepState expected = ui::StepState::done) {
  auto* page = w.maneuverPage(w.currentId());
  QVERIFY(page);
  if (auto* box = page->findChild<QDoubleSpinBox*>(QStringLiteral("value"))) type_into(box, value);
  click(button(page, "record"));
  QTRY_COMPARE(w.context()->state(page->step()), expected);
  QVERIFY(w.context()->steps().has_recording());
}

// On the forward page: record the 0.55 m push, Next, record one spin turn —
// the two maneuvers a calibration cannot do without.
inline void record_push_and_spin(W& w) {
  record(w, 0.55);
  next(w, W::kSpin);
  record(w, 1.0);
}

// From the spin page to Results, lateral and drive skipped (not recorded).
inline void skip_to_results(W& w) {
  next(w, W::kLateral);
  next(w, W::kDrive);
  next(w, W::kResults);
}

inline QString page_text(QWidget* w, const char* label) {
  auto* l = w->findChild<QLabel*>(QString::fromLatin1(label));
  return l ? l->text() : QStringLiteral("<no %1>").arg(QString::fromLatin1(label));
}

// ODOMICE_WIZARD_SCREENSHOTS=DIR: each page as a user sees it, into
// DIR/wizard-NAME.png. docs/screenshots/ holds the committed ones, made
// under Xvfb: ODOMICE_WIZARD_SCREENSHOTS=$PWD/docs/screenshots QT_QPA_PLATFORM=xcb
// xvfb-run -a -s '-screen 0 1280x1024x24' BUILD/tests/tst_calibration_wizard (and tst_wizard_guidance).
inline void shot(QWidget& w, const char* name) {
  const QString dir = qEnvironmentVariable("ODOMICE_WIZARD_SCREENSHOTS");
  if (dir.isEmpty()) return;
  QApplication::processEvents();
  QVERIFY(w.grab().save(dir + QStringLiteral("/wizard-%1.png").arg(QString::fromLatin1(name))));
}

}  // namespace odomice::wizard_test
