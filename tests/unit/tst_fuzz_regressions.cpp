// SPDX-License-Identifier: MIT
// Replays the fuzz targets' inputs through the same harness the libFuzzer
// binaries run (tests/fuzz/fuzz_harness.cpp), in the ordinary build:
//  - every seed in tests/fuzz/corpus/<target>/ is a real-format example and
//    must be accepted (recordings: with frames);
//  - every reproducer in tests/fuzz/regressions/<target>/ once crashed, hung
//    or broke a contract; it must now run through the harness (which aborts
//    on a broken contract) with the outcome listed in kExpected below.
// Under the asan preset this also replays them with ASan + UBSan.
#include <QDir>
#include <QFile>
#include <QTest>

#include <cstdint>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "fuzz_harness.hpp"
#include "read_file.hpp"

using namespace odomice::fuzz;

namespace {

using Harness = Outcome (*)(const std::uint8_t*, std::size_t);

struct Target {
  const char* name;
  Harness run;
  bool recording;
};

const Target kTargets[] = {
    {"fuzz_libinput_record", run_libinput_record, true},
    {"fuzz_evemu", run_evemu, true},
    {"fuzz_calibration", run_calibration, false},
    {"fuzz_raw_frames", run_raw_frames, false},
};
constexpr int kTargetCount = int(std::size(kTargets));

// What each reproducer must give now: "" = accepted, else a substring of the
// error message. Keyed by "<target>/<file>".
const std::map<std::string, std::string> kExpected = {
    // A recording declaring no devices (the writer refuses to make one) was
    // accepted as a source with no devices.
    {"fuzz_libinput_record/ndevices_zero.yaml", "the recording lists no devices (ndevices: 0)"},
};

using odomice::test::read_all;

}  // namespace

class TestFuzzRegressions : public QObject {
  Q_OBJECT
 private slots:
  void seeds_are_accepted_data() {
    QTest::addColumn<int>("target");
    QTest::addColumn<QString>("path");
    int rows = 0;
    for (int t = 0; t < kTargetCount; ++t) {
      const QDir dir(QStringLiteral(ODOMICE_FUZZ_DIR "/corpus/") + QLatin1String(kTargets[t].name));
      for (const QString& f : dir.entryList(QDir::Files, QDir::Name)) {
        QTest::newRow(qPrintable(QLatin1String(kTargets[t].name) + QLatin1Char('/') + f)) << t << dir.filePath(f);
        ++rows;
      }
    }
    QVERIFY2(rows >= 8, "the seed corpus is missing");
  }
  void seeds_are_accepted() {
    QFETCH(int, target);
    QFETCH(QString, path);
    const QByteArray bytes = read_all(path);
    QVERIFY2(!bytes.isEmpty(), qPrintable(path));
    const Outcome o = kTargets[target].run(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                           static_cast<std::size_t>(bytes.size()));
    QVERIFY2(o.accepted, o.error.c_str());
    QVERIFY2(o.error.empty(), o.error.c_str());
    if (kTargets[target].recording) QVERIFY2(o.frames >= 4, qPrintable(QString::number(o.frames)));
  }

  void reproducers_are_handled_data() {
    QTest::addColumn<int>("target");
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("key");
    for (int t = 0; t < kTargetCount; ++t) {
      const QDir dir(QStringLiteral(ODOMICE_FUZZ_DIR "/regressions/") + QLatin1String(kTargets[t].name));
      for (const QString& f : dir.entryList(QDir::Files, QDir::Name)) {
        const QString key = QLatin1String(kTargets[t].name) + QLatin1Char('/') + f;
        QTest::newRow(qPrintable(key)) << t << dir.filePath(f) << key;
      }
    }
  }
  void reproducers_are_handled() {
    QFETCH(int, target);
    QFETCH(QString, path);
    QFETCH(QString, key);
    const auto expected = kExpected.find(key.toStdString());
    QVERIFY2(expected != kExpected.end(), qPrintable(key + QStringLiteral(": add its expected outcome to kExpected")));
    const QByteArray bytes = read_all(path);
    const Outcome o = kTargets[target].run(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                           static_cast<std::size_t>(bytes.size()));
    if (expected->second.empty()) {
      QVERIFY2(o.accepted && o.error.empty(), o.error.c_str());
    } else {
      QVERIFY2(o.error.find(expected->second) != std::string::npos,
               qPrintable(QStringLiteral("expected '%1', got '%2'")
                              .arg(QString::fromStdString(expected->second), QString::fromStdString(o.error))));
    }
  }

  void every_expected_reproducer_exists() {
    for (const auto& [key, _] : kExpected)
      QVERIFY2(QFile::exists(QStringLiteral(ODOMICE_FUZZ_DIR "/regressions/") + QString::fromStdString(key)),
               key.c_str());
  }
};

QTEST_GUILESS_MAIN(TestFuzzRegressions)
#include "tst_fuzz_regressions.moc"
