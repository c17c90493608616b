// SPDX-License-Identifier: MIT
// Calibration JSON: round trip, unknown keys kept, every bad field named,
// atomic save never touching the previous file on failure.
#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <sstream>

#include "odomice/calibration_file.hpp"

using namespace odomice;

namespace {

const char* kGood = R"({
  "format": "odomice-calibration", "version": 1, "surface": "EUROBOT playfield",
  "team_note": {"kept": true},
  "mice": [
    {"device": {"port": "usb-0000:00:14.0-1", "name": "Genius Laser Mouse", "node": "/dev/input/event5", "serial": "X1"},
     "theta_rad": 3.1363, "position_m": [0.0782, -0.1294], "counts_per_m": [64000.0, 64200.0], "colour": "red"},
    {"device": {"port": "usb-0000:00:14.0-2"},
     "theta_rad": 3.1346, "position_m": [-0.0803, -0.1298], "counts_per_m": [66300, 66300]}
  ]
})";

std::string read_all(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

class TestCalibrationFile : public QObject {
  Q_OBJECT
 private slots:
  void parses_all_fields() {
    auto cal = parse_calibration(kGood, "good.json");
    QVERIFY2(cal.ok(), cal.ok() ? "" : cal.error().message.c_str());
    QCOMPARE(cal->surface, std::string("EUROBOT playfield"));
    QCOMPARE(cal->mice.size(), std::size_t(2));
    QCOMPARE(cal->mice[0].device.port, std::string("usb-0000:00:14.0-1"));
    QCOMPARE(cal->mice[0].theta_rad, 3.1363);
    QCOMPARE(cal->mice[0].position_m.y, -0.1294);
    QCOMPARE(cal->mice[0].counts_per_m.y, 64200.0);
    QCOMPARE(cal->mice[1].counts_per_m.x, 66300.0);
  }

  void round_trip_keeps_unknown_keys() {
    auto cal = parse_calibration(kGood, "good.json");
    QVERIFY(cal.ok());
    cal->mice[1].theta_rad = 1.5;
    const std::string text = serialize_calibration(*cal);
    QVERIFY(text.find("\"team_note\"") != std::string::npos);
    QVERIFY(text.find("\"colour\"") != std::string::npos);
    QVERIFY(text.find("\"serial\"") != std::string::npos);
    auto again = parse_calibration(text, "again.json");
    QVERIFY(again.ok());
    QCOMPARE(again->mice[1].theta_rad, 1.5);
    QCOMPARE(again->mice[0].counts_per_m.x, 64000.0);
  }

  void bad_input_names_the_field_data() {
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("expected");
    QTest::newRow("not json") << "{ nope" << "not valid JSON";
    QTest::newRow("empty") << "" << "not valid JSON";
    QTest::newRow("array") << "[]" << "must be a JSON object";
    QTest::newRow("format") << R"({"format":"x","version":1,"mice":[]})" << "field format";
    QTest::newRow("version") << R"({"format":"odomice-calibration","version":2,"mice":[]})"
                             << "field version must be 1";
    QTest::newRow("no mice") << R"({"format":"odomice-calibration","version":1})"
                             << "field mice is missing";
    const QString head = QStringLiteral(R"({"format":"odomice-calibration","version":1,"mice":[)");
    QTest::newRow("no theta") << head + QStringLiteral(R"({"device":{},"position_m":[0,0],"counts_per_m":[1000,1000]}]})")
                              << "field mice[0].theta_rad is missing";
    QTest::newRow("nan") << head + QStringLiteral(R"({"device":{},"theta_rad":NaN,"position_m":[0,0],"counts_per_m":[1000,1000]}]})")
                         << "not valid JSON";  // JSON has no NaN literal
    QTest::newRow("zero res") << head + QStringLiteral(R"({"device":{},"theta_rad":0,"position_m":[0,0],"counts_per_m":[0,1000]}]})")
                              << "field mice[0].counts_per_m[0] must be a resolution";
    QTest::newRow("string pos") << head + QStringLiteral(R"({"device":{},"theta_rad":0,"position_m":["a",0],"counts_per_m":[1000,1000]}]})")
                                << "field mice[0].position_m[0] must be a number";
    QTest::newRow("short pos") << head + QStringLiteral(R"({"device":{},"theta_rad":0,"position_m":[0],"counts_per_m":[1000,1000]}]})")
                               << "field mice[0].position_m must be an array of 2 numbers";
    QTest::newRow("dup port") << head + QStringLiteral(R"({"device":{"port":"p"},"theta_rad":0,"position_m":[0,0],"counts_per_m":[1000,1000]},)"
                                                      R"({"device":{"port":"p"},"theta_rad":0,"position_m":[0,0],"counts_per_m":[1000,1000]}]})")
                              << "field mice[1].device.port must be unique";
  }
  void bad_input_names_the_field() {
    QFETCH(QString, json);
    QFETCH(QString, expected);
    auto cal = parse_calibration(json.toStdString(), "bad.json");
    QVERIFY(!cal.ok());
    QCOMPARE(cal.error().code, Errc::parse_error);
    const QString msg = QString::fromStdString(cal.error().message);
    QVERIFY2(msg.startsWith(QStringLiteral("bad.json:")), qPrintable(msg));
    QVERIFY2(msg.contains(expected), qPrintable(msg));
  }

  void syntax_error_names_line_and_column() {
    auto cal = parse_calibration("{\n  \"format\": \"odomice-calibration\",\n  \"version\": NaN\n}", "nan.json");
    QVERIFY(!cal.ok());
    QCOMPARE(QString::fromStdString(cal.error().message), QStringLiteral("nan.json:3:14: not valid JSON"));
  }

  void missing_file_is_not_found() {
    auto cal = load_calibration("/nonexistent/cal.json");
    QVERIFY(!cal.ok());
    QCOMPARE(cal.error().code, Errc::not_found);
    QVERIFY(cal.error().message.find("/nonexistent/cal.json") != std::string::npos);
  }

  void save_is_atomic_and_failure_keeps_previous() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("cal.json"));
    auto cal = parse_calibration(kGood, "good.json");
    QVERIFY(cal.ok());
    QVERIFY(save_calibration(*cal, path.toStdString()).ok());
    const std::string before = read_all(path);
    auto loaded = load_calibration(path.toStdString());
    QVERIFY(loaded.ok());
    QCOMPARE(loaded->mice[0].counts_per_m.y, 64200.0);
    // Disk full mid-write (RLIMIT_FSIZE; works as root too): the save fails,
    // the error says so, the previous file is byte-identical, no temp left.
    for (int i = 0; i < 200; ++i) cal->mice.push_back(cal->mice[0]);
    for (std::size_t i = 0; i < cal->mice.size(); ++i) cal->mice[i].device.port = "p" + std::to_string(i);
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit small = old;
    small.rlim_cur = 4096;
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
    const Status st = save_calibration(*cal, path.toStdString());
    setrlimit(RLIMIT_FSIZE, &old);
    QVERIFY(!st.ok());
    QCOMPARE(st.error().code, Errc::io_error);
    QVERIFY2(st.error().message.find("previous file is unchanged") != std::string::npos,
             st.error().message.c_str());
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("cal.json")});
    QCOMPARE(read_all(path), before);
  }
};

QTEST_GUILESS_MAIN(TestCalibrationFile)
#include "tst_calibration_file.moc"
