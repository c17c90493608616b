// SPDX-License-Identifier: MIT
// The command-line habits of `odomice` (issue 15): --version prints the
// project version, and `odomice` alone prints the help to stdout with exit 0
// (a new user's first try), the same text as --help.
#include <QTest>

#include "process_run.hpp"

namespace {

using Run = odomice::test::TextRun;

Run run_cli(const QStringList& args) {
  return odomice::test::as_text(odomice::test::run_process(QStringLiteral(ODOMICE_CLI), args, 30000));
}

// In the order `odomice --help` lists them (command_line.cpp).
const QStringList kSubcommands{
    QStringLiteral("simulate"), QStringLiteral("info"),    QStringLiteral("track"),
    QStringLiteral("calibrate"), QStringLiteral("export"), QStringLiteral("devices"),
    QStringLiteral("record"),   QStringLiteral("udev-rule"), QStringLiteral("serve")};

}  // namespace

class TestCliConventions : public QObject {
  Q_OBJECT

 private slots:
  void version_is_the_project_version() {
    const Run r = run_cli({QStringLiteral("--version")});
    QCOMPARE(r.exit_code, 0);
    QCOMPARE(r.out, QStringLiteral("odomice " ODOMICE_EXPECTED_VERSION "\n"));
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
  }

  void no_arguments_prints_the_help() {
    const Run bare = run_cli({});
    QCOMPARE(bare.exit_code, 0);
    QVERIFY2(bare.err.isEmpty(), qPrintable(bare.err));
    const Run help = run_cli({QStringLiteral("--help")});
    QCOMPARE(help.exit_code, 0);
    QCOMPARE(bare.out, help.out);
    // Every subcommand, in order, each on its own line of the list.
    qsizetype at = bare.out.indexOf(QStringLiteral("Subcommands:"));
    QVERIFY2(at >= 0, qPrintable(bare.out));
    for (const QString& sub : kSubcommands) {
      const qsizetype next = bare.out.indexOf(QStringLiteral("\n  ") + sub + QLatin1Char(' '), at);
      QVERIFY2(next > at, qPrintable(sub + QStringLiteral(" missing or out of order in:\n") + bare.out));
      at = next;
    }
    QVERIFY2(bare.out.contains(QStringLiteral("--version")), qPrintable(bare.out));
  }

  void a_subcommand_still_runs_and_a_wrong_one_is_a_usage_error() {
    const Run devices = run_cli({QStringLiteral("devices"), QStringLiteral("--help")});
    QCOMPARE(devices.exit_code, 0);
    QVERIFY2(devices.out.contains(QStringLiteral("--json")), qPrintable(devices.out));
    const Run two = run_cli({QStringLiteral("devices"), QStringLiteral("devices")});
    QCOMPARE(two.exit_code, 2);
    QVERIFY2(two.err.startsWith(QStringLiteral("odomice: ")), qPrintable(two.err));
  }
};

QTEST_GUILESS_MAIN(TestCliConventions)
#include "tst_cli_conventions.moc"
