// SPDX-License-Identifier: MIT
// End-to-end tests of the odomice command line (docs/design.md#command-line): real
// processes, real files, exit codes and the one-line error contract.
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include "all_frames.hpp"
#include "odomice/pose_csv.hpp"
#include "process_run.hpp"
#include "read_file.hpp"

namespace {

using Run = odomice::test::TextRun;

// `odomice ARGS`, killed after 120 s.
Run run_cli(const QStringList& args) {
  return odomice::test::as_text(odomice::test::run_process(QStringLiteral(ODOMICE_CLI), args, 120000));
}

QString resource(const char* rel) {
  return QStringLiteral(ODOMICE_RESOURCES_DIR "/") + QString::fromLatin1(rel);
}

void write_file(const QString& path, const QByteArray& contents) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(contents);
}

// A small valid libinput-record file with one mouse; the bad-input rows below
// each break exactly one thing of it.
QByteArray recording(const QByteArray& version = "1", const QByteArray& ndevices = "1",
                     const QByteArray& last_event = "    - [  0,   9000,   2,   1,   -3] # EV_REL / REL_Y -3\n") {
  return "# libinput record\nversion: " + version + "\nndevices: " + ndevices +
         "\nlibinput:\n  version: \"1.22.1\"\nsystem:\n  kernel: \"6.1.0\"\n"
         "devices:\n- node: /dev/input/event5\n  evdev:\n    # Name: Test Mouse\n"
         "    name: \"Test Mouse\"\n    id: [3, 1133, 49271, 273]\n    codes:\n"
         "      0: [0, 1, 2] # EV_SYN\n      1: [272, 273, 274] # EV_KEY\n      2: [0, 1, 8] # EV_REL\n"
         "    properties: []\n  events:\n"
         "  - evdev:\n    - [  0,   1000,   2,   0,    5] # EV_REL / REL_X 5\n"
         "    - [  0,   1000,   0,   0,    0] # ------------ SYN_REPORT (0) ---------- +0ms\n"
         "  - evdev:\n" + last_event +
         "    - [  0,   9000,   0,   0,    0] # ------------ SYN_REPORT (0) ---------- +8ms\n";
}

// A second device's section, appended after the first device's events.
const char* kMouseCodes = "      0: [0, 1, 2] # EV_SYN\n      1: [272, 273] # EV_KEY\n      2: [0, 1, 8] # EV_REL\n";
const char* kKeyboardCodes = "      0: [0, 1, 4, 17, 20] # EV_SYN\n      1: [1, 2, 3, 30, 31] # EV_KEY\n"
                             "      4: [4] # EV_MSC\n      17: [0, 1, 2] # EV_LED\n";

QByteArray second_device(const QByteArray& name, const QByteArray& node, const char* codes) {
  return "- node: /dev/input/" + node + "\n  evdev:\n    # Name: " + name + "\n    name: \"" + name +
         "\"\n    id: [3, 16700, 8195, 272]\n    codes:\n" + codes + "    properties: []\n  events:\n"
         "  - evdev:\n    - [  0,   4000,   4,   4,  30] # EV_MSC / MSC_SCAN 30\n"
         "    - [  0,   4000,   0,   0,    0] # ------------ SYN_REPORT (0) ---------- +4ms\n";
}

const char* kCalibration = R"({"format":"odomice-calibration","version":1,"surface":"test",
  "mice":[{"device":{"port":"","name":"Test Mouse","node":"/dev/input/event5"},
  "theta_rad":0,"position_m":[0,0],"counts_per_m":[64000,64000]}]})";

}  // namespace

class TestCli : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

 private slots:
  void simulate_info_track_end_to_end() {
    // Noise-free arcs with 3 mice at 125 Hz: the tracked end must be within
    // 1 mm of the simulator's truth (issue #2's accuracy target; quantisation
    // is 1/64000 m per count, the alignment error far below a millimetre).
    const QString mice = resource("mice/three-ideal-125hz.json");
    Run sim = run_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("arcs"),
                       QStringLiteral("--mice"), mice, QStringLiteral("--ideal"), QStringLiteral("--seed"),
                       QStringLiteral("7"), QStringLiteral("-o"), path("arcs.yaml"), QStringLiteral("--truth"),
                       path("truth.csv")});
    QVERIFY2(sim.exit_code == 0, qPrintable(sim.err));
    QVERIFY(sim.err.isEmpty());

    Run info = run_cli({QStringLiteral("info"), path("arcs.yaml"), QStringLiteral("--json")});
    QVERIFY2(info.exit_code == 0, qPrintable(info.err));
    QVERIFY2(info.out.contains(QStringLiteral("\"sum_rel_x\"")), qPrintable(info.out));
    QCOMPARE(info.out.count(QStringLiteral("\"rate_hz\"")), 3);

    Run track = run_cli({QStringLiteral("track"), QStringLiteral("--params"), mice, path("arcs.yaml"),
                         QStringLiteral("-o"), path("poses.csv")});
    QVERIFY2(track.exit_code == 0, qPrintable(track.err));
    auto poses = odomice::read_pose_csv(path("poses.csv").toStdString());
    auto truth = odomice::read_pose_csv(path("truth.csv").toStdString());
    QVERIFY(poses.ok() && truth.ok());
    QVERIFY(poses->size() > 100);
    const auto& end = poses->back().pose;
    const auto& true_end = truth->back().pose;
    const double err_m = std::hypot(end.x_m - true_end.x_m, end.y_m - true_end.y_m);
    const double path_m = std::hypot(true_end.x_m, true_end.y_m);
    qInfo("end error %.3f mm (truth ends %.3f m from the start)", err_m * 1e3, path_m);
    QVERIFY2(err_m <= 1e-3, qPrintable(QStringLiteral("end error %1 mm").arg(err_m * 1e3)));

    // Same result on stdout, header first.
    Run to_stdout = run_cli({QStringLiteral("track"), QStringLiteral("--params"), mice, path("arcs.yaml")});
    QCOMPARE(to_stdout.exit_code, 0);
    QVERIFY(to_stdout.out.startsWith(QStringLiteral("t_s,x_m,y_m,phi_rad")));
    QFile f(path("poses.csv"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(to_stdout.out, QString::fromUtf8(f.readAll()));
  }

  void simulate_writes_the_faults_data() {
    QTest::addColumn<QString>("mice");
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<QString>("summary");  // in the stderr line
    QTest::addColumn<QString>("kinds");    // every kind the CSV holds
    QTest::newRow("one lifting, arcs") << QStringLiteral("mice/five-one-lifting.json") << QStringLiteral("arcs")
                                       << QStringLiteral("mouse 3: ") << QStringLiteral("lifted");
    QTest::newRow("slow sensor, fast") << QStringLiteral("mice/five-slow-sensor.json") << QStringLiteral("fast")
                                       << QStringLiteral("mouse 2: over speed ") << QStringLiteral("over_speed");
    QTest::newRow("general, bumpy") << QStringLiteral("mice/five-general.json") << QStringLiteral("bumpy")
                                    << QStringLiteral("mouse 5: ") << QStringLiteral("lifted");
  }
  void simulate_writes_the_faults() {
    // --faults writes simulated_faults() (mouse from 1, seconds on the
    // recording's clock); the recording has no frame of a mouse inside its
    // lifted intervals, nor past the limit of the slow one for long.
    QFETCH(QString, mice);
    QFETCH(QString, scenario);
    QFETCH(QString, summary);
    QFETCH(QString, kinds);
    Run sim = run_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), scenario, QStringLiteral("--mice"),
                       resource(qPrintable(mice)), QStringLiteral("--duration"), QStringLiteral("30"),
                       QStringLiteral("-o"), path("faulty.yaml"), QStringLiteral("--faults"), path("faults.csv")});
    QVERIFY2(sim.exit_code == 0, qPrintable(sim.err));
    QVERIFY2(sim.err.startsWith(QStringLiteral("odomice: simulated faults: ")) && sim.err.contains(summary) &&
                 sim.err.trimmed().count(QLatin1Char('\n')) == 0,
             qPrintable(sim.err));
    QFile f(path("faults.csv"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.value(0), QStringLiteral("mouse,kind,begin_s,end_s"));
    QVERIFY(lines.size() > 5);
    const auto rec = odomice::test::read_recording(path("faulty.yaml").toStdString());
    QVERIFY2(rec.error.empty(), rec.error.c_str());
    for (int i = 1; i < lines.size(); ++i) {
      const QStringList cells = lines[i].split(QLatin1Char(','));
      QCOMPARE(cells.size(), 4);
      QCOMPARE(cells[1], kinds);
      bool ok_m = false, ok_b = false, ok_e = false;
      const int mouse = cells[0].toInt(&ok_m);
      const double begin_s = cells[2].toDouble(&ok_b), end_s = cells[3].toDouble(&ok_e);
      QVERIFY(ok_m && ok_b && ok_e && mouse >= 1 && mouse <= 5 && begin_s >= 1.0 && end_s > begin_s);
      if (cells[1] != QStringLiteral("lifted")) continue;
      const auto begin_us = std::llround(begin_s * 1e6), end_us = std::llround(end_s * 1e6);
      for (const odomice::Frame& fr : rec.frames)
        QVERIFY2(fr.device != mouse - 1 || fr.t_us < begin_us || fr.t_us >= end_us, qPrintable(lines[i]));
    }
  }

  void simulate_faults_to_an_unwritable_file() {
    Run sim = run_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("forward"),
                       QStringLiteral("-o"), path("ok.yaml"), QStringLiteral("--faults"),
                       QStringLiteral("/nonexistent-dir/faults.csv")});
    QCOMPARE(sim.exit_code, 1);
    QVERIFY2(sim.err.startsWith(QStringLiteral("odomice: ")) && sim.err.contains(QStringLiteral("/nonexistent-dir/faults.csv")),
             qPrintable(sim.err));
    // A healthy robot has no fault to report: the CSV is just its header, stderr stays quiet.
    Run healthy = run_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("forward"),
                           QStringLiteral("-o"), path("ok.yaml"), QStringLiteral("--faults"), path("none.csv")});
    QVERIFY2(healthy.exit_code == 0 && healthy.err.isEmpty(), qPrintable(healthy.err));
    QFile f(path("none.csv"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray("mouse,kind,begin_s,end_s\n"));
  }

  void track_csv_names_each_mouse_health() {
    // Mouse 3 of four-one-faulty.json reads 20 % long: its health_2 column
    // must say so while the robot moves, the healthy mice's must not.
    const QString mice = resource("mice/four-one-faulty.json");
    Run sim = run_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("square"),
                       QStringLiteral("--mice"), mice, QStringLiteral("--seed"), QStringLiteral("5"),
                       QStringLiteral("-o"), path("faulty.yaml")});
    QVERIFY2(sim.exit_code == 0, qPrintable(sim.err));
    Run track = run_cli({QStringLiteral("track"), QStringLiteral("--params"), mice, path("faulty.yaml")});
    QVERIFY2(track.exit_code == 0, qPrintable(track.err));
    const QStringList lines = track.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QVERIFY(lines.size() > 100);
    const QStringList header = lines[0].split(QLatin1Char(','));
    // The older columns keep their places; the new ones come last.
    QCOMPARE(header.mid(0, 7), QStringLiteral("t_s,x_m,y_m,phi_rad,vx_m,vy_m,omega_rad").split(QLatin1Char(',')));
    QCOMPARE(header.mid(7, 4), QStringLiteral("residual_m_0,residual_m_1,residual_m_2,residual_m_3").split(QLatin1Char(',')));
    QCOMPARE(header.mid(11, 4), QStringLiteral("outlier_0,outlier_1,outlier_2,outlier_3").split(QLatin1Char(',')));
    QCOMPARE(header.mid(15), QStringLiteral("health_0,health_1,health_2,health_3,coasted").split(QLatin1Char(',')));
    const QStringList words{QStringLiteral("ok"),      QStringLiteral("outlier"),   QStringLiteral("silent"),
                            QStringLiteral("dropped"), QStringLiteral("removed"),   QStringLiteral("saturated"),
                            QStringLiteral("noisy")};
    int moving = 0, coasted = 0;
    int flagged[4] = {0, 0, 0, 0}, outlier_word[4] = {0, 0, 0, 0};
    for (qsizetype r = 1; r < lines.size(); ++r) {
      const QStringList f = lines[r].split(QLatin1Char(','));
      QCOMPARE(f.size(), header.size());
      for (int i = 0; i < 4; ++i) {
        const QString& h = f[15 + i];
        QVERIFY2(words.contains(h), qPrintable(lines[r]));
        // The outlier flag and the word agree.
        if (h == QStringLiteral("outlier")) QCOMPARE(f[11 + i], QStringLiteral("1"));
        if (std::hypot(f[4].toDouble(), f[5].toDouble()) < 1e-4) continue;  // < 10 mm/s: too slow to tell
        if (i == 0) ++moving;
        if (h != QStringLiteral("ok")) ++flagged[i];
        if (h == QStringLiteral("outlier")) ++outlier_word[i];
      }
      QVERIFY2(f[19] == QStringLiteral("0") || f[19] == QStringLiteral("1"), qPrintable(lines[r]));
      coasted += f[19] == QStringLiteral("1");
    }
    qInfo("%d moving steps; not ok: %d %d %d %d; coasted steps: %d", moving, flagged[0], flagged[1], flagged[2],
          flagged[3], coasted);
    QVERIFY(moving > 100);
    QVERIFY2(flagged[2] > moving * 9 / 10, qPrintable(QString::number(flagged[2])));
    QVERIFY(outlier_word[2] > 0);
    for (int i : {0, 1, 3}) QVERIFY2(flagged[i] < moving / 50, qPrintable(QString::number(flagged[i])));
    QCOMPARE(coasted, 0);  // three good mice: always one to trust
  }

  void every_mouse_too_fast_warns_and_max_sensor_speed_overrides() {
    // Every sensor of five-general.json tracks to 3 m/s and its calibration
    // says so; on the fast drive (up to 1.6 m/s) nothing is saturated. Told
    // that every sensor tracks only 0.3 m/s, track flags them all where the
    // robot is faster; when that leaves no mouse it can trust, it warns.
    const QString mice = resource("mice/five-general.json");
    Run sim = run_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("fast"),
                       QStringLiteral("--mice"), mice, QStringLiteral("--seed"), QStringLiteral("2"),
                       QStringLiteral("--duration"), QStringLiteral("6"), QStringLiteral("-o"), path("fast.yaml")});
    QVERIFY2(sim.exit_code == 0, qPrintable(sim.err));
    auto saturated_rows = [](const QString& csv) {
      int rows = 0;
      for (const QString& line : csv.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
        rows += line.contains(QStringLiteral(",saturated")) ? 1 : 0;
      return rows;
    };
    Run plain = run_cli({QStringLiteral("track"), QStringLiteral("--params"), mice, path("fast.yaml")});
    QVERIFY2(plain.exit_code == 0, qPrintable(plain.err));
    QCOMPARE(saturated_rows(plain.out), 0);
    QVERIFY2(!plain.err.contains(QStringLiteral("no mouse could be trusted")), qPrintable(plain.err));
    Run slow = run_cli({QStringLiteral("track"), QStringLiteral("--params"), mice, QStringLiteral("--max-sensor-speed"),
                        QStringLiteral("0.3"), path("fast.yaml")});
    QVERIFY2(slow.exit_code == 0, qPrintable(slow.err));
    QVERIFY2(saturated_rows(slow.out) > 100, qPrintable(QString::number(saturated_rows(slow.out))));
    // A limit outside 0.05-20 m/s is a usage error naming the option.
    Run bad = run_cli({QStringLiteral("track"), QStringLiteral("--params"), mice, QStringLiteral("--max-sensor-speed"),
                       QStringLiteral("0"), path("fast.yaml")});
    QCOMPARE(bad.exit_code, 2);
    QVERIFY2(bad.err.contains(QStringLiteral("--max-sensor-speed")), qPrintable(bad.err));
  }

  void a_run_without_any_trusted_mouse_says_so() {
    // All five sensors truly lose track above 0.5 m/s (and the calibration
    // says 0.5): on the fast drive they all go quiet at once; the pose then
    // coasts, the CSV says coasted, and stderr says when.
    QByteArray text = odomice::test::read_all(resource("mice/five-general.json"));
    text.replace("\"max_speed_mps\": 3.0", "\"max_speed_mps\": 0.5");
    QVERIFY(text.count("\"max_speed_mps\": 0.5") == 10);  // both, for every mouse
    write_file(path("slow-mice.json"), text);
    Run sim = run_cli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("fast"),
                       QStringLiteral("--mice"), path("slow-mice.json"), QStringLiteral("--seed"), QStringLiteral("3"),
                       QStringLiteral("--duration"), QStringLiteral("6"), QStringLiteral("-o"), path("lost.yaml")});
    QVERIFY2(sim.exit_code == 0, qPrintable(sim.err));
    Run track = run_cli({QStringLiteral("track"), QStringLiteral("--params"), path("slow-mice.json"), path("lost.yaml")});
    QVERIFY2(track.exit_code == 0, qPrintable(track.err));
    QVERIFY2(track.err.contains(QStringLiteral("warning: no mouse could be trusted from")), qPrintable(track.err));
    QVERIFY2(track.out.contains(QStringLiteral(",1\n")), "no coasted row");
  }

  void info_sums_of_a_known_file() {
    write_file(path("small.yaml"), recording());
    Run info = run_cli({QStringLiteral("info"), path("small.yaml"), QStringLiteral("--json")});
    QVERIFY2(info.exit_code == 0, qPrintable(info.err));
    QVERIFY2(info.out.contains(QStringLiteral("\"sum_rel_x\": 5")), qPrintable(info.out));
    QVERIFY2(info.out.contains(QStringLiteral("\"sum_rel_y\": -3")), qPrintable(info.out));
    QVERIFY2(info.out.contains(QStringLiteral("\"frames\": 2")), qPrintable(info.out));
  }

  void bad_input_data() {
    QTest::addColumn<QString>("command");   // info | track
    QTest::addColumn<QByteArray>("recording");
    QTest::addColumn<QByteArray>("calibration");
    QTest::addColumn<QString>("names");     // what the one stderr line must contain
    const QByteArray cal = kCalibration;
    QTest::newRow("empty file") << "info" << QByteArray() << cal << "rec.yaml";
    QByteArray binary(4096, '\0');
    for (int i = 0; i < binary.size(); ++i) binary[i] = char((i * 7919) & 0xff);
    QTest::newRow("binary") << "info" << binary << cal << "rec.yaml";
    QTest::newRow("wrong version") << "info" << recording("2") << cal << "rec.yaml:2";
    QTest::newRow("wrong ndevices") << "info" << recording("1", "3") << cal << "rec.yaml";
    QTest::newRow("malformed event")
        << "info" << recording("1", "1", "    - [  0,   9000,   2,   1 ] # short\n") << cal << "rec.yaml:24";
    QTest::newRow("out of range event")
        << "info" << recording("1", "1", "    - [  0, 2000000,   2,   1,   -3]\n") << cal << "rec.yaml:24";
    QTest::newRow("value not a number")
        << "info" << recording("1", "1", "    - [  0,   9000,   2,   1,  abc]\n") << cal << "rec.yaml:24";
    QTest::newRow("calibration missing field")
        << "track" << recording()
        << QByteArray(R"({"format":"odomice-calibration","version":1,"mice":[{"device":{},"position_m":[0,0],"counts_per_m":[1,1]}]})")
        << "cal.json: field mice[0].theta_rad";
    QTest::newRow("calibration NaN")
        << "track" << recording()
        << QByteArray("{\"format\":\"odomice-calibration\",\"version\":1,\"mice\":[{\"device\":{},\n\"theta_rad\":NaN}]}")
        << "cal.json:2";
    QTest::newRow("calibration zero resolution")
        << "track" << recording()
        << QByteArray(R"({"format":"odomice-calibration","version":1,"mice":[{"device":{},"theta_rad":0,"position_m":[0,0],"counts_per_m":[64000,0]}]})")
        << "cal.json: field mice[0].counts_per_m[1]";
    QTest::newRow("calibration missing file") << "track-nocal" << recording() << cal << "nope.json";
    QTest::newRow("recording missing file") << "info-nofile" << QByteArray() << cal << "missing.yaml";
  }
  void bad_input() {
    QFETCH(QString, command);
    QFETCH(QByteArray, recording);
    QFETCH(QByteArray, calibration);
    QFETCH(QString, names);
    write_file(path("rec.yaml"), recording);
    write_file(path("cal.json"), calibration);
    QStringList args;
    if (command == QStringLiteral("info"))
      args = {QStringLiteral("info"), path("rec.yaml")};
    else if (command == QStringLiteral("info-nofile"))
      args = {QStringLiteral("info"), path("missing.yaml")};
    else if (command == QStringLiteral("track"))
      args = {QStringLiteral("track"), QStringLiteral("--params"), path("cal.json"), path("rec.yaml")};
    else
      args = {QStringLiteral("track"), QStringLiteral("--params"), path("nope.json"), path("rec.yaml")};
    Run r = run_cli(args);
    QCOMPARE(r.exit_code, 2);
    QVERIFY(r.out.isEmpty());
    const QStringList lines = r.err.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QVERIFY2(lines.size() == 1, qPrintable(r.err));
    QVERIFY2(lines[0].startsWith(QStringLiteral("odomice: ")), qPrintable(r.err));
    QVERIFY2(lines[0].contains(names), qPrintable(r.err));
  }

  void usage_errors_data() {
    QTest::addColumn<QStringList>("args");
    // `odomice` alone prints the help and exits 0: tst_cli_conventions.
    QTest::newRow("unknown subcommand") << QStringList{QStringLiteral("fly")};
    QTest::newRow("track without params") << QStringList{QStringLiteral("track"), QStringLiteral("x.yaml")};
    QTest::newRow("period too short")
        << QStringList{QStringLiteral("track"), QStringLiteral("--params"), QStringLiteral("c.json"),
                       QStringLiteral("--period-ms"), QStringLiteral("0.5"), QStringLiteral("x.yaml")};
    QTest::newRow("period too long")
        << QStringList{QStringLiteral("track"), QStringLiteral("--params"), QStringLiteral("c.json"),
                       QStringLiteral("--period-ms"), QStringLiteral("101"), QStringLiteral("x.yaml")};
    QTest::newRow("unknown method")
        << QStringList{QStringLiteral("track"), QStringLiteral("--params"), QStringLiteral("c.json"),
                       QStringLiteral("--method"), QStringLiteral("magic"), QStringLiteral("x.yaml")};
    QTest::newRow("unknown scenario")
        << QStringList{QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("loop"),
                       QStringLiteral("-o"), QStringLiteral("/tmp/odomice-never.yaml")};
  }
  void usage_errors() {
    QFETCH(QStringList, args);
    Run r = run_cli(args);
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.trimmed().count(QLatin1Char('\n')) == 0 && r.err.startsWith(QStringLiteral("odomice: ")),
             qPrintable(r.err));
  }

  void device_without_port_matches_by_order() {
    write_file(path("rec.yaml"), recording());
    write_file(path("cal2.json"),
               R"({"format":"odomice-calibration","version":1,"mice":[{"device":{"port":"usb-x","node":"/dev/input/event9"},)"
               R"("theta_rad":0,"position_m":[0,0],"counts_per_m":[64000,64000]}]})");
    // The recorded device has no port, so it falls back to order and matches.
    Run ok = run_cli({QStringLiteral("track"), QStringLiteral("--params"), path("cal2.json"), path("rec.yaml")});
    QVERIFY2(ok.exit_code == 0, qPrintable(ok.err));
  }

  void an_uncalibrated_mouse_is_left_out_with_a_warning() {
    // Two recorded mice, one calibrated: the second matches nothing; it is
    // named once in a warning and tracking goes on without it.
    write_file(path("cal.json"), kCalibration);
    write_file(path("rec2.yaml"), recording("1", "2") + second_device("Other Mouse", "event6", kMouseCodes));
    Run r = run_cli({QStringLiteral("track"), QStringLiteral("--params"), path("cal.json"), path("rec2.yaml")});
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    QVERIFY2(r.err.count(QStringLiteral("Other Mouse")) == 1 && r.err.contains(QStringLiteral("left out")),
             qPrintable(r.err));
    QVERIFY2(r.out.startsWith(QStringLiteral("t_s,")), qPrintable(r.out));
  }

  void a_keyboard_in_the_recording_is_skipped_silently() {
    // libinput record of the robot's mouse and the desktop's keyboard: the
    // keyboard declares no REL_X/REL_Y and is no candidate, not even by order.
    write_file(path("cal.json"), kCalibration);
    write_file(path("kbd.yaml"), recording("1", "2") + second_device("Dell Wired Keyboard", "event3", kKeyboardCodes));
    Run r = run_cli({QStringLiteral("track"), QStringLiteral("--params"), path("cal.json"), path("kbd.yaml")});
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    write_file(path("rec1.yaml"), recording());
    Run plain = run_cli({QStringLiteral("track"), QStringLiteral("--params"), path("cal.json"), path("rec1.yaml")});
    QCOMPARE(r.out, plain.out);  // the same rows as without the keyboard
  }

  void fewer_than_two_matched_mice_is_bad_input() {
    // A two-mouse calibration, a recording of one mouse: no rotation can be
    // measured; the error says how many matched.
    write_file(path("cal2m.json"),
               R"({"format":"odomice-calibration","version":1,"surface":"test","mice":[
      {"device":{"port":"usb-1","name":"A","node":"/dev/input/event7"},"theta_rad":0,"position_m":[0,0.1],"counts_per_m":[64000,64000]},
      {"device":{"port":"usb-2","name":"B","node":"/dev/input/event8"},"theta_rad":0,"position_m":[0,-0.1],"counts_per_m":[64000,64000]}]})");
    write_file(path("rec1.yaml"), recording());
    Run r = run_cli({QStringLiteral("track"), QStringLiteral("--params"), path("cal2m.json"), path("rec1.yaml")});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains(QStringLiteral("1 of the source's devices match a mouse of the calibration (need 2)")),
             qPrintable(r.err));
  }

  void a_calibrated_mouse_missing_from_the_recording_is_a_warning() {
    // Three calibrated mice, a recording of two: tracking goes on with the
    // two, and the third is named.
    write_file(path("cal3m.json"),
               R"({"format":"odomice-calibration","version":1,"surface":"test","mice":[
      {"device":{"port":"","name":"Test Mouse","node":"/dev/input/event5"},"theta_rad":0,"position_m":[0,0.1],"counts_per_m":[64000,64000]},
      {"device":{"port":"","name":"Other Mouse","node":"/dev/input/event6"},"theta_rad":0,"position_m":[0,-0.1],"counts_per_m":[64000,64000]},
      {"device":{"port":"usb-3","name":"Third Mouse","node":"/dev/input/event9"},"theta_rad":0,"position_m":[0.1,0],"counts_per_m":[64000,64000]}]})");
    write_file(path("rec2.yaml"), recording("1", "2") + second_device("Other Mouse", "event6", kMouseCodes));
    Run r = run_cli({QStringLiteral("track"), QStringLiteral("--params"), path("cal3m.json"), path("rec2.yaml")});
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    QVERIFY2(r.err.contains(QStringLiteral("calibrated mouse 3 'Third Mouse' (port usb-3) is not in the source")),
             qPrintable(r.err));
    QVERIFY2(!r.err.contains(QStringLiteral("left out")), qPrintable(r.err));  // both recorded mice matched
  }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
