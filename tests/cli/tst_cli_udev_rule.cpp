// SPDX-License-Identifier: MIT
// `odomice udev-rule CAL.json` end to end (docs/design.md#command-line): the rule that hides
// the calibrated mice from the desktop, its syntax, and the one-line errors.
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "process_run.hpp"

namespace {

using Run = odomice::test::TextRun;

// `odomice ARGS`, killed after 30 s.
Run run_cli(const QStringList& args) {
  return odomice::test::as_text(odomice::test::run_process(QStringLiteral(ODOMICE_CLI), args, 30000));
}

QByteArray calibration(const QByteArray& port1, const QByteArray& port2 = "usb-0000:00:14.0-2.1") {
  return R"({"format":"odomice-calibration","version":1,"surface":"EUROBOT playfield","mice":[
    {"device":{"port":")" + port1 + R"(","name":"Genius Laser Mouse","node":"/dev/input/event5"},
     "theta_rad":3.1363,"position_m":[0.0782,-0.1294],"counts_per_m":[64000,64200]},
    {"device":{"port":")" + port2 + R"(","name":"Logitech","node":""},
     "theta_rad":0,"position_m":[-0.08,-0.13],"counts_per_m":[64000,64000]},
    {"device":{"port":"","name":"no port","node":"/dev/input/event9"},
     "theta_rad":0,"position_m":[-0.08,0.19],"counts_per_m":[64000,64000]}]})";
}

// One udev key: KEY or KEY{ATTR}, an operator, a quoted value (udev(7)).
// (No raw string R"re(...)re" here: moc 6.4 then skipped the Q_OBJECT below.)
const QRegularExpression kKey(QStringLiteral("^\\s*[A-Z_]+(\\{[A-Za-z_]+\\})?(==|!=|\\+=|=)\"[^\"]*\"\\s*$"));

}  // namespace

class TestCliUdevRule : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  QString write(const char* name, const QByteArray& contents) {
    const QString path = dir_.filePath(QString::fromLatin1(name));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
    f.write(contents);
    return path;
  }

 private slots:
  void rule_hides_each_calibrated_port() {
    const QString cal = write("cal.json", calibration("usb-0000:00:14.0-1"));
    const Run run = run_cli({QStringLiteral("udev-rule"), cal});
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    QVERIFY2(run.err.isEmpty(), qPrintable(run.err));

    QStringList rules;
    for (const QString& line : run.out.split(QLatin1Char('\n'))) {
      if (line.isEmpty() || line.startsWith(QLatin1Char('#'))) continue;
      // Every key of every line is well formed (udev ignores a whole line otherwise).
      for (const QString& key : line.split(QLatin1Char(',')))
        QVERIFY2(kKey.match(key).hasMatch(), qPrintable(QStringLiteral("bad key '%1' in: %2").arg(key, line)));
      if (line.contains(QStringLiteral("ATTRS{phys}"))) rules << line;
    }
    // The two mice with a port, nothing else (the third has none).
    QCOMPARE(rules.size(), 2);
    const QString ports[] = {QStringLiteral("usb-0000:00:14.0-1"), QStringLiteral("usb-0000:00:14.0-2.1")};
    for (int i = 0; i < 2; ++i) {
      const QString& r = rules[i];
      // phys is the port + "/inputN" (docs/design.md#sources): the "/input*" keeps
      // port -1 from matching -1.2 behind a hub.
      QVERIFY2(r.contains(QStringLiteral("ATTRS{phys}==\"%1/input*\"").arg(ports[i])), qPrintable(r));
      QVERIFY2(r.startsWith(QStringLiteral("KERNEL==\"event*|mouse*\"")), qPrintable(r));
      QVERIFY2(r.contains(QStringLiteral("ENV{LIBINPUT_IGNORE_DEVICE}=\"1\"")), qPrintable(r));
      QVERIFY2(r.contains(QStringLiteral("ENV{ID_INPUT_MOUSE}=\"\"")), qPrintable(r));
      QVERIFY2(r.contains(QStringLiteral("ENV{ID_INPUT}=\"\"")), qPrintable(r));
      // Still readable by the input group (70-odomice.rules no longer matches).
      QVERIFY2(r.contains(QStringLiteral("GROUP=\"input\"")), qPrintable(r));
      QVERIFY2(r.contains(QStringLiteral("TAG+=\"odomice\"")), qPrintable(r));
    }
    QVERIFY(run.out.contains(QStringLiteral("SUBSYSTEM!=\"input\", GOTO=\"odomice_hide_end\"")));
    QVERIFY(run.out.contains(QStringLiteral("LABEL=\"odomice_hide_end\"")));
    // How to install it, and which mouse was left out, as comments.
    QVERIFY(run.out.contains(QStringLiteral("# Install")));
    QVERIFY(run.out.contains(QStringLiteral("/etc/udev/rules.d/71-odomice-hide.rules")));
    QVERIFY(run.out.contains(QStringLiteral("udevadm control --reload")));
    QVERIFY(run.out.contains(QStringLiteral("# mouse 3 (no port): no device.port")));

    // -o writes the same text.
    const QString out = dir_.filePath(QStringLiteral("71-odomice-hide.rules"));
    const Run to_file = run_cli({QStringLiteral("udev-rule"), cal, QStringLiteral("-o"), out});
    QVERIFY2(to_file.exit_code == 0, qPrintable(to_file.err));
    QFile f(out);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(f.readAll()), run.out);
  }

  void errors_data() {
    QTest::addColumn<QByteArray>("contents");
    QTest::addColumn<QString>("message");
    QTest::newRow("glob in port") << calibration("usb-0000:00:14.0-*") << QStringLiteral("mice[0].device.port");
    QTest::newRow("quote in port") << calibration("usb-0\\\"x") << QStringLiteral("mice[0].device.port");
    QTest::newRow("simulated mice only")
        << calibration("sim-1", "sim-2") << QStringLiteral("no calibrated mouse has a USB port");
    QTest::newRow("not a calibration") << QByteArray("{\"format\":\"x\"}") << QStringLiteral("format");
  }
  void errors() {
    QFETCH(QByteArray, contents);
    QFETCH(QString, message);
    const QString cal = write("bad.json", contents);
    const Run run = run_cli({QStringLiteral("udev-rule"), cal});
    QCOMPARE(run.exit_code, 2);
    QVERIFY(run.out.isEmpty());
    QVERIFY2(run.err.contains(message), qPrintable(run.err));
    QVERIFY2(run.err.contains(cal), qPrintable(run.err));  // names the file
    QCOMPARE(run.err.count(QLatin1Char('\n')), 1);         // one line
  }

  void missing_file_and_usage() {
    const Run missing = run_cli({QStringLiteral("udev-rule"), dir_.filePath(QStringLiteral("nope.json"))});
    QCOMPARE(missing.exit_code, 2);
    QCOMPARE(missing.err.count(QLatin1Char('\n')), 1);
    const Run usage = run_cli({QStringLiteral("udev-rule")});
    QCOMPARE(usage.exit_code, 2);
    QCOMPARE(usage.err.count(QLatin1Char('\n')), 1);
  }
};

QTEST_GUILESS_MAIN(TestCliUdevRule)
#include "tst_cli_udev_rule.moc"
