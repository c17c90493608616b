// SPDX-License-Identifier: MIT
// The GUI's "Hide calibrated mice from the desktop…" (File menu): it shows the
// same rule as `odomice udev-rule` for the calibration in use, Copy puts it on
// the clipboard, Save writes it; a calibration without USB ports is an error
// in the status bar, not a dialog.
#include <QAction>
#include <QClipboard>
#include <QGuiApplication>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include "app_settings.hpp"
#include "dialogs/udev_rule_dialog.hpp"
#include "main_window.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/udev_rule.hpp"
#include "tracking_session.hpp"

using namespace odomice;
using namespace odomice::ui;

class TestUdevRuleDialog : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString cal_;

  QAction* action(MainWindow& w) { return w.findChild<QAction*>(QStringLiteral("action_udev_rule")); }

 private slots:
  void initTestCase() {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("settings")));
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("settings")));
    Calibration c;
    c.surface = QStringLiteral("test").toStdString();
    MouseModel m;
    m.device.port = "usb-0000:00:14.0-1";
    m.counts_per_m = {64000.0, 64000.0};
    c.mice = {m, m};
    c.mice[1].device.port = "usb-0000:00:14.0-2";
    c.mice[1].position_m = {0.1, 0.0};
    cal_ = dir_.filePath(QStringLiteral("robot.json"));
    QVERIFY(save_calibration(c, cal_.toStdString()));
  }

  void shows_copies_and_saves_the_cli_rule() {
    AppSettings().setLastCalibration(cal_);  // the simulator tracks without a file: the last one is used
    TrackingSession session;
    MainWindow window(&session);
    QVERIFY(action(window));
    action(window)->trigger();
    auto* dialog = window.findChild<UdevRuleDialog*>();
    QVERIFY2(dialog, qPrintable(window.statusBar()->currentMessage()));

    auto expected = udev_hide_rule(*load_calibration(cal_.toStdString()), cal_.toStdString());
    QVERIFY(expected);
    const QString rule = QString::fromStdString(*expected);
    QCOMPARE(dialog->findChild<QPlainTextEdit*>(QStringLiteral("udev_rule_text"))->toPlainText(), rule);
    QVERIFY(rule.contains(QStringLiteral("ATTRS{phys}==\"usb-0000:00:14.0-2/input*\"")));

    dialog->findChild<QPushButton*>(QStringLiteral("udev_rule_copy"))->click();
    QCOMPARE(QGuiApplication::clipboard()->text(), rule);

    const QString saved = dir_.filePath(QStringLiteral("71-odomice-hide.rules"));
    QString error;
    QVERIFY2(dialog->saveTo(saved, &error), qPrintable(error));
    QFile f(saved);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(f.readAll()), rule);
    QVERIFY(!dialog->saveTo(dir_.filePath(QStringLiteral("no/such/dir/x.rules")), &error));
    QVERIFY2(!error.isEmpty(), "a failed save says why");
  }

  void simulated_mice_are_an_error_in_the_status_bar() {
    AppSettings().setLastCalibration(QStringLiteral(ODOMICE_RESOURCES_DIR "/mice/three-ideal-125hz.json"));
    TrackingSession session;
    MainWindow window(&session);
    action(window)->trigger();
    QVERIFY(!window.findChild<UdevRuleDialog*>());
    const QString status = window.statusBar()->currentMessage();
    QVERIFY2(status.contains(QStringLiteral("no calibrated mouse has a USB port")), qPrintable(status));
  }
};

QTEST_MAIN(TestUdevRuleDialog)
#include "tst_udev_rule_dialog.moc"
