// The MCAP writer's bytes (core/src/interop/mcap_writer.cpp) against a file
// laid out by hand from the spec (tests/interop/make_tiny_mcap.py, zlib's
// CRC-32), the CRC against its published check value, the channel schemas
// against docs/remote-protocol.md, and the run export's message counts.
// Reading real exports with an independent reader is tst_mcap_interop.
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>
#include <string>

#include "../../core/src/interop/foxglove_json.hpp"
#include "odomice/mcap_writer.hpp"
#include "odomice/run_mcap.hpp"

using namespace odomice;

namespace {

QByteArray read_all(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll();
}

McapSink memory_sink(std::string& out) {
  return [&out](const std::uint8_t* data, std::size_t size) {
    out.append(reinterpret_cast<const char*>(data), size);
    return true;
  };
}

std::uint64_t le64(const std::string& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + std::size_t(i)]);
  return v;
}

// First offset of the hex dump where two byte strings differ, for messages.
QString first_difference(const std::string& got, const QByteArray& want) {
  const std::size_t n = std::min<std::size_t>(got.size(), std::size_t(want.size()));
  for (std::size_t i = 0; i < n; ++i)
    if (got[i] != want[qsizetype(i)])
      return QStringLiteral("byte %1: got 0x%2, want 0x%3")
          .arg(i)
          .arg(static_cast<unsigned char>(got[i]), 2, 16, QLatin1Char('0'))
          .arg(static_cast<unsigned char>(want[qsizetype(i)]), 2, 16, QLatin1Char('0'));
  return QStringLiteral("sizes %1 and %2").arg(got.size()).arg(want.size());
}

}  // namespace

class TestMcapWriter : public QObject {
  Q_OBJECT

 private slots:
  void crc32_check_value() {
    // The CRC-32 (IEEE) check value of "123456789" is 0xCBF43926 (zlib,
    // PNG and MCAP all use this CRC); continuing from a partial result must
    // give the same as one pass.
    QCOMPARE(mcap_crc32("123456789", 9), 0xCBF43926u);
    QCOMPARE(mcap_crc32("6789", 4, mcap_crc32("12345", 5)), 0xCBF43926u);
    QCOMPARE(mcap_crc32("", 0), 0u);
  }

  void tiny_file_matches_the_hand_laid_golden_bytes() {
    std::string bytes;
    McapWriter w(memory_sink(bytes), QStringLiteral("memory").toStdString());
    const auto schema = w.add_schema("S", "E", "{}");
    const auto channel = w.add_channel(schema, "/t", "json");
    QCOMPARE(schema, std::uint16_t{1});
    QCOMPARE(channel, std::uint16_t{1});
    w.write_message(channel, 5, 6, "{}");
    QVERIFY(w.finish().ok());

    const QByteArray want = read_all(QStringLiteral(ODOMICE_INTEROP_DATA_DIR "/tiny.mcap"));
    QCOMPARE(want.size(), 563);
    QVERIFY2(bytes == want.toStdString(), qPrintable(first_difference(bytes, want)));

    // A few fields read back by hand: leading and trailing magic, the Header
    // record (opcode 1, length 15 = two strings: "" and "odomice"), and the
    // Footer's summary_start pointing just past DataEnd (opcode 0x0F).
    const std::string magic("\x89MCAP0\r\n", 8);
    QCOMPARE(bytes.substr(0, 8), magic);
    QCOMPARE(bytes.substr(bytes.size() - 8), magic);
    QCOMPARE(int(static_cast<unsigned char>(bytes[8])), 0x01);
    QCOMPARE(le64(bytes, 9), std::uint64_t{15});
    QCOMPARE(bytes.substr(21, 4), std::string("\x07\0\0\0", 4));
    QCOMPARE(bytes.substr(25, 7), std::string("odomice"));
    const std::size_t footer = bytes.size() - 8 - 29;  // opcode + length + 8 + 8 + 4
    QCOMPARE(int(static_cast<unsigned char>(bytes[footer])), 0x02);
    const std::uint64_t summary_start = le64(bytes, footer + 9);
    QCOMPARE(int(static_cast<unsigned char>(bytes[summary_start - 13])), 0x0F);
  }

  void chunks_split_by_size_and_every_message_is_counted() {
    // 1 KiB chunks, 100 messages of ~100 bytes: several chunks, each with
    // its own index; the Statistics record counts all 100 messages.
    std::string bytes;
    McapWriterOptions o;
    o.chunk_size_bytes = 1024;
    McapWriter w(memory_sink(bytes), "memory", o);
    const auto ch = w.add_channel(w.add_schema("S", "jsonschema", "{}"), "/t", "json");
    const std::string payload(100, 'x');
    for (int i = 0; i < 100; ++i) w.write_message(ch, std::uint64_t(i) * 10, std::uint64_t(i) * 10, payload);
    QVERIFY(w.finish().ok());
    QCOMPARE(w.message_count(), std::uint64_t{100});
    // Each message record is 1 + 8 + 22 + 100 = 131 bytes, so a chunk closes
    // after 8 of them (8 × 131 = 1048 ≥ 1024): 13 chunks, the last with 4.
    std::size_t chunks = 0;
    for (std::size_t at = 8; at + 9 <= bytes.size() - 8;) {
      const auto op = static_cast<unsigned char>(bytes[at]);
      if (op == 0x06) ++chunks;
      if (op == 0x0F) break;
      at += 9 + le64(bytes, at + 1);
    }
    QCOMPARE(chunks, std::size_t{13});
  }

  void a_message_on_an_unknown_channel_is_an_error() {
    std::string bytes;
    McapWriter w(memory_sink(bytes), "test.mcap");
    w.write_message(3, 0, 0, "{}");
    QVERIFY(w.failed());
    const Status st = w.finish();
    QVERIFY(!st.ok());
    QCOMPARE(st.error().code, Errc::invalid_argument);
    QVERIFY2(st.error().message.find("test.mcap") != std::string::npos, st.error().message.c_str());
  }

  void a_file_appears_only_when_finished() {
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("run.mcap")).toStdString();
    {
      auto w = McapWriter::create_file(path);
      QVERIFY(w.ok());
      w->add_schema("S", "E", "{}");
      // Abandoned without finish(): neither run.mcap nor a temporary file stays.
    }
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 0);
    auto w = McapWriter::create_file(path);
    QVERIFY(w.ok());
    w->write_message(w->add_channel(w->add_schema("S", "E", "{}"), "/t", "json"), 5, 6, "{}");
    QVERIFY(w->finish().ok());
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden),
             QStringList{QStringLiteral("run.mcap")});
    QVERIFY(read_all(QString::fromStdString(path)).startsWith("\x89MCAP0\r\n"));
  }

  void unwritable_place_is_an_io_error_naming_it() {
    auto w = McapWriter::create_file("/nonexistent-dir/run.mcap");
    QVERIFY(!w.ok());
    QCOMPARE(w.error().code, Errc::io_error);
    QVERIFY2(w.error().message.starts_with("/nonexistent-dir/run.mcap: "), w.error().message.c_str());
  }

  void schemas_are_the_documented_ones_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("schema");
    QTest::newRow("pose") << QStringLiteral("foxglove.PoseInFrame")
                          << QString::fromStdString(std::string(foxglove::pose_in_frame_schema()));
    QTest::newRow("tf") << QStringLiteral("foxglove.FrameTransform")
                        << QString::fromStdString(std::string(foxglove::frame_transform_schema()));
    QTest::newRow("health") << QStringLiteral("odomice.MouseHealth")
                            << QString::fromStdString(std::string(foxglove::mouse_health_schema()));
    QTest::newRow("frames") << QStringLiteral("odomice.RawFrames")
                            << QString::fromStdString(std::string(foxglove::raw_frames_schema()));
  }
  void schemas_are_the_documented_ones() {
    // docs/remote-protocol.md quotes the schema text the server advertises;
    // the export must carry the same text so a file and the stream agree.
    QFETCH(QString, name);
    QFETCH(QString, schema);
    const QString doc = QString::fromUtf8(read_all(QStringLiteral(ODOMICE_DOCS_DIR "/remote-protocol.md")));
    QVERIFY2(!doc.isEmpty(), "docs/remote-protocol.md is missing");
    const QRegularExpression block(QStringLiteral("```json\\n(\\{\"title\":\"") +
                                   QRegularExpression::escape(name) + QStringLiteral("\".*?)\\n```"));
    const auto m = block.match(doc);
    QVERIFY2(m.hasMatch(), qPrintable(name + QStringLiteral(": no schema block in the protocol doc")));
    QCOMPARE(schema, m.captured(1));
  }

  void json_strings_are_escaped_and_valid_utf8() {
    std::string out;
    foxglove::append_json_string(out, "a\"b\\c\n\x01 \xC3\xA9 \xFF end");
    // é (C3 A9) passes, 0xFF is not UTF-8: U+FFFD (EF BF BD).
    QCOMPARE(out, std::string("\"a\\\"b\\\\c\\n\\u0001 \xC3\xA9 \xEF\xBF\xBD end\""));
  }

  void pose_message_is_the_documented_example() {
    // The protocol doc's example pose (t = 12.34 s, φ = 0.2 rad): the same
    // fields in the same order, z = sin(0.1) and w = cos(0.1) in their
    // shortest round-trip form (Python's repr gives the same digits).
    std::string out;
    foxglove::append_pose_in_frame(out, foxglove::to_ns(12.34), Pose2{0.5, 0.1, 0.2});
    QCOMPARE(out, std::string(R"({"timestamp":{"sec":12,"nsec":340000000},"frame_id":"world",)"
                              R"("pose":{"position":{"x":0.5,"y":0.1,"z":0},)"
                              R"("orientation":{"x":0,"y":0,"z":0.09983341664682815,"w":0.9950041652780258}}})"));
  }

  void run_export_writes_one_message_per_step_and_channel() {
    // Three steps of two mice and five frames with a 10 ms batch: 3 poses,
    // 3 transforms, 3 health messages, 3 × 2 mouse poses, and the frames in
    // two batches (t = 0..9 ms, then 10 ms..).
    std::string bytes;
    std::vector<DeviceInfo> devices(2);
    devices[0].name = "A";
    devices[1].name = "B";
    std::vector<MouseModel> mice(2);
    mice[1].position_m = {0.1, 0.0};
    RunMcapExporter x(McapWriter(memory_sink(bytes), "memory"), devices, mice, {0, 1});
    for (std::int64_t t_us : {1000, 5000, 9999, 10000, 15000})
      x.add_frame(Frame{t_us, DeviceIndex(t_us % 2), t_us == 9999 ? FrameKind::dropped : FrameKind::motion, 1, 2});
    Step s;
    s.residual_m = {0.0, 0.0};
    s.outlier = {0, 0};
    s.health = {MouseHealth::ok, MouseHealth::ok};
    for (int i = 1; i <= 3; ++i) {
      s.t_s = 0.01 * i;
      x.add_step(s);
    }
    QVERIFY(x.finish().ok());
    QCOMPARE(x.counts().steps, std::uint64_t{3});
    QCOMPARE(x.counts().mouse_poses, std::uint64_t{6});
    QCOMPARE(x.counts().frame_batches, std::uint64_t{2});
    QCOMPARE(x.counts().frames, std::uint64_t{5});
    // The dropped marker of device 1 (mouse 1) shows in the health messages.
    QVERIFY(bytes.find(R"("index":1,"name":"B","port":"","status":"ok","residual_m":0,"outlier":false,"dropped_count":1)") !=
            std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TestMcapWriter)
#include "tst_mcap_writer.moc"
