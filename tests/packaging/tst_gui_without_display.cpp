// SPDX-License-Identifier: MIT
// `odomice-gui --version` and `--help` on a computer without a display (a
// headless robot, ssh, a package smoke test): no DISPLAY, no WAYLAND_DISPLAY,
// no QT_QPA_PLATFORM. They answer on stdout with exit 0 instead of aborting
// for want of a Qt platform plugin (issue 15).
#include <QProcess>
#include <QTest>

namespace {

struct Run {
  int exit_code = -1;
  QString out, err;
};

Run run_gui_headless(const QStringList& args) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) env.remove(QString::fromLatin1(name));
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(ODOMICE_GUI), args);
  Run r;
  if (!p.waitForFinished(20000)) {
    p.kill();
    p.waitForFinished();
    return r;
  }
  r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

}  // namespace

class TestGuiWithoutDisplay : public QObject {
  Q_OBJECT

 private slots:
  void version_is_the_project_version() {
    for (const QString& flag : {QStringLiteral("--version"), QStringLiteral("-v")}) {
      const Run r = run_gui_headless({flag});
      QCOMPARE(r.exit_code, 0);
      QCOMPARE(r.out, QStringLiteral("odomice-gui " ODOMICE_EXPECTED_VERSION "\n"));
      QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    }
  }

  void help_lists_every_option() {
    const Run r = run_gui_headless({QStringLiteral("--help")});
    QCOMPARE(r.exit_code, 0);
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    QVERIFY2(r.out.startsWith(QStringLiteral("Usage: ")), qPrintable(r.out));
    for (const char* option : {"--simulate", "--params <CAL.json>", "--replay <REC.yaml>", "--version", "--help"})
      QVERIFY2(r.out.contains(QString::fromLatin1(option)), option);
  }
};

QTEST_GUILESS_MAIN(TestGuiWithoutDisplay)
#include "tst_gui_without_display.moc"
