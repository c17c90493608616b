// SPDX-License-Identifier: MIT
// End to end: odomice simulate → calibrate → export (docs/design.md#command-line), with the
// real binary, real files and real compilers for the C header.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include "odomice/calibration_export.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/simulator.hpp"
#include "process_run.hpp"
#include "read_file.hpp"

namespace {

using odomice::test::read_all;
using Run = odomice::test::TextRun;

// A program's output as text, waited for up to 2 minutes (the CLI
// calibrating, a C compiler on the exported header).
Run run(const QString& program, const QStringList& args) {
  return odomice::test::as_text(odomice::test::run_process(program, args, 120000));
}
Run cli(const QStringList& args) { return run(QStringLiteral(ODOMICE_CLI), args); }

QString mice_file() { return QStringLiteral(ODOMICE_RESOURCES_DIR "/mice/default.json"); }

}  // namespace

class TestCliCalibrate : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

  void simulate(const char* scenario, const char* seed, const char* out) {
    Run r = cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QString::fromLatin1(scenario),
                     QStringLiteral("--mice"), mice_file(), QStringLiteral("--seed"), QString::fromLatin1(seed),
                     QStringLiteral("-o"), path(out)});
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    simulate("forward", "1", "fwd.yaml");
    simulate("lateral", "2", "lat.yaml");
    simulate("spin", "3", "spin.yaml");
  }

  // The default robot (4 mice, axes 1–2 % apart, noise): every parameter
  // within 4σ of the truth by the uncertainty the file itself reports (by
  // chance exceeded with p ≈ 6e-5 per parameter), and σ small enough to
  // matter (θ < 0.05°, position < 0.3 mm, resolution < 0.15 %).
  void calibrate_recovers_truth_within_reported_uncertainty() {
    Run r = cli({QStringLiteral("calibrate"), QStringLiteral("--forward"), path("fwd.yaml"),
                     QStringLiteral("--distance"), QStringLiteral("0.55"), QStringLiteral("--spin"),
                     path("spin.yaml"), QStringLiteral("--turns"), QStringLiteral("1"), QStringLiteral("--lateral"),
                     path("lat.yaml"), QStringLiteral("--lateral-distance"), QStringLiteral("0.55"),
                     QStringLiteral("--surface"), QStringLiteral("kitchen table"), QStringLiteral("-o"),
                     path("cal.json")});
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    auto cal = odomice::load_calibration(path("cal.json").toStdString());
    QVERIFY2(cal.ok(), cal.ok() ? "" : cal.error().message.c_str());
    QCOMPARE(QString::fromStdString(cal->surface), QStringLiteral("kitchen table"));
    auto truth = odomice::load_simulated_robot(mice_file().toStdString());
    QVERIFY(truth.ok());
    QCOMPARE(cal->mice.size(), truth->mice.size());

    const QJsonObject doc = QJsonDocument::fromJson(read_all(path("cal.json"))).object();
    QCOMPARE(doc.value(QStringLiteral("method")).toString(), QStringLiteral("joint"));
    QVERIFY(doc.value(QStringLiteral("created")).toString().endsWith(QLatin1Char('Z')));
    QCOMPARE(doc.value(QStringLiteral("maneuvers")).toArray().size(), 3);
    const QJsonArray mice = doc.value(QStringLiteral("mice")).toArray();
    for (qsizetype i = 0; i < mice.size(); ++i) {
      const auto& got = cal->mice[static_cast<std::size_t>(i)];
      const auto& want = truth->mice[static_cast<std::size_t>(i)].truth;
      const QJsonObject u = mice[i].toObject().value(QStringLiteral("uncertainty")).toObject();
      const double s_theta = u.value(QStringLiteral("theta_rad")).toDouble();
      const QJsonArray s_pos = u.value(QStringLiteral("position_m")).toArray();
      const QJsonArray s_c = u.value(QStringLiteral("counts_per_m")).toArray();
      QVERIFY(s_theta > 0 && s_theta < 0.05 * M_PI / 180);
      QVERIFY(s_pos[0].toDouble() > 0 && s_pos[0].toDouble() < 0.3e-3);
      QVERIFY(s_c[1].toDouble() > 0 && s_c[1].toDouble() < 0.0015 * got.counts_per_m.y);
      const QString msg = QStringLiteral("mouse %1").arg(i + 1);
      QVERIFY2(std::abs(std::remainder(got.theta_rad - want.theta_rad, 2 * M_PI)) < 4 * s_theta, qPrintable(msg));
      QVERIFY2(std::abs(got.position_m.x - want.position_m.x) < 4 * s_pos[0].toDouble(), qPrintable(msg));
      QVERIFY2(std::abs(got.position_m.y - want.position_m.y) < 4 * s_pos[1].toDouble(), qPrintable(msg));
      QVERIFY2(std::abs(got.counts_per_m.x - want.counts_per_m.x) < 4 * s_c[0].toDouble(), qPrintable(msg));
      QVERIFY2(std::abs(got.counts_per_m.y - want.counts_per_m.y) < 4 * s_c[1].toDouble(), qPrintable(msg));
    }
  }

  // Bad or mismatched input: exit 2, one stderr line naming the file, and
  // the existing -o byte-for-byte untouched.
  void failures_leave_output_untouched_data() {
    QTest::addColumn<QString>("spin");
    QTest::addColumn<QString>("named");
    QTest::newRow("missing file") << path("nope.yaml") << QStringLiteral("nope.yaml");
    QTest::newRow("other mice") << path("spin3.yaml") << QStringLiteral("spin3.yaml");
    QTest::newRow("truncated header") << path("trunc.yaml") << QStringLiteral("trunc.yaml");
  }
  void failures_leave_output_untouched() {
    QFETCH(QString, spin);
    QFETCH(QString, named);
    Run sim = cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("spin"),
                       QStringLiteral("--mice"), QStringLiteral(ODOMICE_RESOURCES_DIR "/mice/three-ideal-125hz.json"),
                       QStringLiteral("-o"), path("spin3.yaml")});
    QVERIFY(sim.exit_code == 0);
    {
      QFile t(path("trunc.yaml"));
      QVERIFY(t.open(QIODevice::WriteOnly));
      t.write(read_all(path("spin.yaml")).left(300));
    }
    const QByteArray sentinel = "{\"previous\": true}\n";
    {
      QFile f(path("keep.json"));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(sentinel);
    }
    Run r = cli({QStringLiteral("calibrate"), QStringLiteral("--forward"), path("fwd.yaml"),
                     QStringLiteral("--distance"), QStringLiteral("0.55"), QStringLiteral("--spin"), spin,
                     QStringLiteral("--turns"), QStringLiteral("1"), QStringLiteral("-o"), path("keep.json")});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.count(QLatin1Char('\n')) == 1 && r.err.contains(named), qPrintable(r.err));
    QCOMPARE(read_all(path("keep.json")), sentinel);
  }

  // The header compiles as C99 and C++17 with warnings as errors, holds the
  // format version and the FNV-1a 64 of the source file, and its values are
  // the calibration's (checked by a program built from it).
  void export_c_header_compiles_data() {
    QTest::addColumn<QString>("compiler");
    QTest::addColumn<QStringList>("flags");
    QTest::addColumn<QString>("ext");
    QTest::newRow("C99") << QStringLiteral("cc")
                         << QStringList{QStringLiteral("-std=c99"), QStringLiteral("-Wall"), QStringLiteral("-Wextra"),
                                        QStringLiteral("-pedantic"), QStringLiteral("-Werror")}
                         << QStringLiteral("c");
    QTest::newRow("C++17") << QStringLiteral("c++")
                           << QStringList{QStringLiteral("-std=c++17"), QStringLiteral("-Wall"),
                                          QStringLiteral("-Wextra"), QStringLiteral("-pedantic"),
                                          QStringLiteral("-Werror")}
                           << QStringLiteral("cpp");
  }
  void export_c_header_compiles() {
    QFETCH(QString, compiler);
    QFETCH(QStringList, flags);
    QFETCH(QString, ext);
    if (QStandardPaths::findExecutable(compiler).isEmpty()) QSKIP("compiler not installed");
    const QString cal = QStringLiteral(ODOMICE_RESOURCES_DIR "/mice/default.json");
    Run r = cli({QStringLiteral("export"), QStringLiteral("--format"), QStringLiteral("c-header"), cal,
                     QStringLiteral("-o"), path("odomice_calibration.h")});
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    const QByteArray header = read_all(path("odomice_calibration.h"));
    const auto hash = odomice::fnv1a64(read_all(cal).toStdString());
    QVERIFY(header.contains("#define ODOMICE_CALIBRATION_FORMAT_VERSION 1"));
    QVERIFY2(header.contains(QByteArray("0x") + QByteArray::number(qulonglong(hash), 16).rightJustified(16, '0')),
             header.constData());
    // mice[2] of default.json: theta 3.1381020, position (-0.0846, 0.1910), counts (67000, 68200).
    const QByteArray program =
        "#include \"odomice_calibration.h\"\n"
        "int main(void) {\n"
        "  const odomice_mouse_calibration *m = &odomice_calibration_mice[2];\n"
        "  if (ODOMICE_CALIBRATION_MOUSE_COUNT != 4) return 1;\n"
        "  if (m->theta_rad != 3.1381020 || m->position_m[0] != -0.0846 || m->counts_per_m[1] != 68200.0) return 2;\n"
        "  if (m->port[4] != '3' || ODOMICE_CALIBRATION_SOURCE_FNV1A64 == 0) return 3;\n"
        "  return 0;\n"
        "}\n";
    const QString src = path("check.") + ext;
    {
      QFile f(src);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(program);
    }
    const QString exe = path("check_") + ext;
    Run cc = run(compiler, flags + QStringList{QStringLiteral("-I"), dir_.path(), src, QStringLiteral("-o"), exe});
    QVERIFY2(cc.exit_code == 0, qPrintable(cc.err));
    Run check = run(exe, {});
    QCOMPARE(check.exit_code, 0);
  }

  // A maneuver in which a mouse lifted off or went too fast (issue 17,
  // item 3): the forward push — nothing can be calibrated without it —
  // fails with exit 2 and one stderr line naming the recording, the mouse,
  // the moment and what to do, and -o is left as it was; a lateral push is
  // left out with a warning and the calibration made without it.
  void rejected_maneuvers() {
    // default.json's mouse 3 lifts off at 3.0 s (in the push's motion) for
    // 0.3 s; its mouse 2 tracks only to 0.05 m/s (pushed at 0.1 m/s), and the
    // previous calibration at -o says so.
    QJsonObject lifting = QJsonDocument::fromJson(read_all(mice_file())).object();
    QJsonArray mice = lifting.value(QStringLiteral("mice")).toArray();
    QJsonObject third = mice[2].toObject(), sim = third.value(QStringLiteral("simulation")).toObject();
    sim.insert(QStringLiteral("lift_offs"), QJsonArray{QJsonObject{{QStringLiteral("t_s"), 3.0}, {QStringLiteral("duration_s"), 0.3}}});
    third.insert(QStringLiteral("simulation"), sim);
    mice[2] = third;
    lifting.insert(QStringLiteral("mice"), mice);
    QJsonObject slow = QJsonDocument::fromJson(read_all(mice_file())).object();
    mice = slow.value(QStringLiteral("mice")).toArray();
    QJsonObject second = mice[1].toObject();
    sim = second.value(QStringLiteral("simulation")).toObject();
    sim.insert(QStringLiteral("max_speed_mps"), 0.05);
    second.insert(QStringLiteral("simulation"), sim);
    second.insert(QStringLiteral("max_speed_mps"), 0.05);
    mice[1] = second;
    slow.insert(QStringLiteral("mice"), mice);
    for (auto [name, doc] : {std::pair{"lifting.json", lifting}, {"slow-sensor.json", slow}}) {
      QFile f(path(name));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(QJsonDocument(doc).toJson());
    }
    auto simulate_with = [&](const char* scenario, const char* file, const char* out) {
      Run r = cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QString::fromLatin1(scenario),
                   QStringLiteral("--mice"), path(file), QStringLiteral("-o"), path(out)});
      QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    };
    simulate_with("forward", "lifting.json", "fwd-lifted.yaml");
    simulate_with("lateral", "lifting.json", "lat-lifted.yaml");
    simulate_with("forward", "slow-sensor.json", "fwd-fast.yaml");
    auto calibrate = [&](const QString& forward, const QStringList& more, const char* out) {
      return cli(QStringList{QStringLiteral("calibrate"), QStringLiteral("--forward"), forward,
                             QStringLiteral("--distance"), QStringLiteral("0.55"), QStringLiteral("--spin"),
                             path("spin.yaml"), QStringLiteral("--turns"), QStringLiteral("1")} +
                 more + QStringList{QStringLiteral("-o"), path(out)});
    };

    Run r = calibrate(path("fwd-lifted.yaml"), {}, "lifted.json");
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.count(QLatin1Char('\n')) == 1, qPrintable(r.err));
    QVERIFY2(r.err.contains(QStringLiteral("fwd-lifted.yaml: mouse 3 (sim-3) lifted off at ")) &&
                 r.err.contains(QStringLiteral(" s into the forward push: it sent nothing for 0.3")) &&
                 r.err.contains(QStringLiteral("without a usable forward push nothing can be calibrated")) &&
                 r.err.contains(QStringLiteral("mount height")),
             qPrintable(r.err));
    // The moment: 3.0 s on the stream clock, the push's first report at ~1.2 s.
    const double at_s = r.err.section(QStringLiteral("lifted off at "), 1).section(QLatin1Char(' '), 0, 0).toDouble();
    QVERIFY2(at_s > 1.7 && at_s < 1.85, qPrintable(r.err));
    QVERIFY(!QFile::exists(path("lifted.json")));

    r = calibrate(path("fwd.yaml"), {QStringLiteral("--lateral"), path("lat-lifted.yaml"),
                                     QStringLiteral("--lateral-distance"), QStringLiteral("0.55")},
                  "without-lateral.json");
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    QVERIFY2(r.err.contains(QStringLiteral("lat-lifted.yaml: mouse 3 (sim-3) lifted off at ")) &&
                 r.err.contains(QStringLiteral("this lateral push is not used")),
             qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("residual lateral push ") + path("lat-lifted.yaml") + QStringLiteral(": not used")) &&
                 r.out.contains(QStringLiteral("(c_x = c_y)")),
             qPrintable(r.out));
    // The file lists it as not used, with the warning that says why.
    const QJsonObject saved = QJsonDocument::fromJson(read_all(path("without-lateral.json"))).object();
    const QJsonArray maneuvers = saved.value(QStringLiteral("maneuvers")).toArray();
    QCOMPARE(maneuvers.size(), 3);
    QCOMPARE(maneuvers[2].toObject().value(QStringLiteral("kind")).toString(), QStringLiteral("lateral push"));
    QCOMPARE(maneuvers[2].toObject().value(QStringLiteral("used")).toBool(true), false);
    QVERIFY(!maneuvers[0].toObject().contains(QStringLiteral("used")));
    QVERIFY(QJsonDocument(saved.value(QStringLiteral("warnings")).toArray()).toJson().contains("this lateral push is not used"));

    // Too fast: the previous calibration (at -o) gives mouse 2's limit.
    QVERIFY(QFile::copy(path("slow-sensor.json"), path("previous.json")));
    const QByteArray before = read_all(path("previous.json"));
    r = calibrate(path("fwd-fast.yaml"), {}, "previous.json");
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains(QStringLiteral("fwd-fast.yaml: mouse 2 (sim-2) lost track at ")) &&
                 r.err.contains(QStringLiteral("above its tracking limit of 0.05 m/s")) &&
                 r.err.contains(QStringLiteral("drive slower (below 0.05 m/s)")),
             qPrintable(r.err));
    QCOMPARE(read_all(path("previous.json")), before);
  }

  void export_yaml_and_json() {
    const QString cal = QStringLiteral(ODOMICE_RESOURCES_DIR "/mice/default.json");
    Run y = cli({QStringLiteral("export"), QStringLiteral("--format"), QStringLiteral("yaml"), cal,
                     QStringLiteral("-o"), path("cal.yaml")});
    QVERIFY2(y.exit_code == 0, qPrintable(y.err));
    const QByteArray yaml = read_all(path("cal.yaml"));
    QVERIFY(yaml.contains("odomice:\n  ros__parameters:\n    format_version: 1\n"));
    QVERIFY2(yaml.contains("    counts_per_m_x: [63300.0, 67400.0, 67000.0, 65500.0]\n"), yaml.constData());
    QVERIFY(yaml.contains("    ports: [\"sim-1\", \"sim-2\", \"sim-3\", \"sim-4\"]\n"));

    Run j = cli({QStringLiteral("export"), QStringLiteral("--format"), QStringLiteral("json"), cal,
                     QStringLiteral("-o"), path("plain.json")});
    QVERIFY2(j.exit_code == 0, qPrintable(j.err));
    auto a = odomice::load_calibration(cal.toStdString());
    auto b = odomice::load_calibration(path("plain.json").toStdString());
    QVERIFY(a.ok() && b.ok());
    QCOMPARE(b->mice.size(), a->mice.size());
    for (std::size_t i = 0; i < a->mice.size(); ++i) {
      QCOMPARE(b->mice[i].theta_rad, a->mice[i].theta_rad);
      QCOMPARE(b->mice[i].counts_per_m.y, a->mice[i].counts_per_m.y);
    }
    QVERIFY(!read_all(path("plain.json")).contains("simulation"));  // only the §5 schema (+ provenance)

    Run bad = cli({QStringLiteral("export"), QStringLiteral("--format"), QStringLiteral("yaml"),
                       path("fwd.yaml"), QStringLiteral("-o"), path("never.yaml")});
    QCOMPARE(bad.exit_code, 2);
    QVERIFY(!QFile::exists(path("never.yaml")));
  }
};

QTEST_GUILESS_MAIN(TestCliCalibrate)
#include "tst_cli_calibrate.moc"
