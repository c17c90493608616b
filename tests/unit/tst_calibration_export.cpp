// SPDX-License-Identifier: MIT
// Calibration files with solve metadata, and the export formats' details.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>

#include "odomice/calibration_export.hpp"
#include "odomice/calibration_file.hpp"

using namespace odomice;

namespace {

CalibrationResult result_with(const std::string& port, const std::string& name) {
  CalibrationResult r;
  MouseModel m;
  m.device = DeviceRef{port, name, "/dev/input/event3"};
  m.theta_rad = 0.25;
  m.position_m = Vec2{0.1, -0.2};
  m.counts_per_m = Vec2{64000.0, 64500.0};
  r.calibration.surface = "blue \"felt\"";
  r.calibration.mice = {m};
  r.sigma = {MouseSigma{1e-4, Vec2{2e-4, NAN}, Vec2{30.0, 31.0}}};
  r.residuals = {ManeuverResidual{ManeuverKind::forward, "push.yaml", 2e-4, {2e-4}}};
  return r;
}

}  // namespace

class TestCalibrationExport : public QObject {
  Q_OBJECT
 private slots:
  // Published FNV-1a 64 test vectors (Fowler/Noll/Vo reference code).
  void fnv1a64_vectors() {
    QCOMPARE(fnv1a64(""), 0xcbf29ce484222325ULL);
    QCOMPARE(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
    QCOMPARE(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  }

  // Metadata survives save → load → save (kept as unknown keys), NaN
  // uncertainties become null, and the loaded parameters are exact.
  void metadata_round_trip() {
    CalibrationInput in;
    Maneuver push;
    push.kind = ManeuverKind::forward;
    push.distance_m = 0.55;
    push.origin = "push.yaml";
    in.maneuvers = {push};
    const Calibration cal = calibration_with_metadata(result_with("usb-1", "m"), in, "2024-01-02T03:04:05Z");
    const std::string text = serialize_calibration(cal);
    QVERIFY(text.find("\"created\": \"2024-01-02T03:04:05Z\"") != std::string::npos);
    QVERIFY(text.find("\"method\": \"joint\"") != std::string::npos);
    QVERIFY(text.find("null") != std::string::npos);
    QVERIFY(text.find("\"distance_m\": 0.55") != std::string::npos);
    auto back = parse_calibration(text, "mem.json");
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().message.c_str());
    QCOMPARE(back->mice[0].theta_rad, 0.25);
    QCOMPARE(back->mice[0].counts_per_m.y, 64500.0);
    QCOMPARE(serialize_calibration(*back), text);
  }

  // The saved "warnings" stay an array of the messages (strings, in order):
  // the codes are for the program that solved, not part of the file format.
  void warnings_are_their_messages() {
    CalibrationResult r = result_with("usb-1", "m");
    r.warnings = {CalibrationIssue{CalibrationIssueCode::two_mice, std::nullopt, "2 mice: mount a third"},
                  CalibrationIssue{CalibrationIssueCode::crooked_push, ManeuverKind::forward, "push.yaml: crooked"}};
    const Calibration cal = calibration_with_metadata(r, CalibrationInput{}, "2024-01-02T03:04:05Z");
    const QJsonObject doc = QJsonDocument::fromJson(QByteArray::fromStdString(serialize_calibration(cal))).object();
    const QJsonArray warnings = doc.value(QStringLiteral("warnings")).toArray();
    QCOMPARE(warnings.size(), 2);
    QCOMPARE(warnings[0].toString(), QStringLiteral("2 mice: mount a third"));
    QCOMPARE(warnings[1].toString(), QStringLiteral("push.yaml: crooked"));
  }

  // Strings that would break C or YAML are escaped; doubles look like doubles.
  void escaping() {
    Calibration cal = result_with("usb-\"1\"", "a\\b?\?=*/\n").calibration;
    cal.mice[0].counts_per_m = Vec2{64000.0, 64500.0};
    const std::string h = export_calibration(cal, ExportFormat::c_header, "x", "evil */ name.json");
    QVERIFY(h.find("\"usb-\\\"1\\\"\"") != std::string::npos);
    QVERIFY(h.find("\"a\\\\b\\077\\077=*/\\012\"") != std::string::npos);
    QVERIFY(h.find("evil * / name.json") != std::string::npos);
    const std::string y = export_calibration(cal, ExportFormat::yaml, "x", "c.json");
    QVERIFY(y.find("surface: \"blue \\\"felt\\\"\"") != std::string::npos);
    QVERIFY(y.find("counts_per_m_x: [64000.0]") != std::string::npos);
    const std::string hash = QString::number(qulonglong(fnv1a64("x")), 16).rightJustified(16, QLatin1Char('0')).toStdString();
    QVERIFY(y.find("source_fnv1a64: \"0x" + hash + "\"") != std::string::npos);
    QVERIFY(h.find("#define ODOMICE_CALIBRATION_SOURCE_FNV1A64 0x" + hash + "ULL") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TestCalibrationExport)
#include "tst_calibration_export.moc"
