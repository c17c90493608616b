// SPDX-License-Identifier: MIT
// The MCAP writer's bytes (core/src/interop/mcap_writer.cpp) against a file
// laid out by hand from the spec (tests/interop/make_tiny_mcap.py, zlib's
// CRC-32), a zstd-compressed file taken apart record by record
// (mcap_layout.hpp: chunks, message indexes, chunk indexes, statistics,
// summary offsets, CRCs), the CRC against its published check value, the
// channel schemas against docs/remote-protocol.md, and the run export's
// message counts. Reading real exports with an independent reader is
// tst_mcap_interop.
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <string>

#include "odomice/foxglove_json.hpp"
#include "mcap_layout.hpp"
#include "odomice/mcap_writer.hpp"
#include "odomice/run_mcap.hpp"
#include "read_file.hpp"

using namespace odomice;

namespace {

using odomice::test::read_all;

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
    // The golden file has an uncompressed chunk (zstd's bytes depend on the
    // library's version; the zstd layout is checked field by field below).
    std::string bytes;
    McapWriterOptions o;
    o.compression = McapCompression::none;
    McapWriter w(memory_sink(bytes), QStringLiteral("memory").toStdString(), o);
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

  void chunks_and_indexes_are_laid_out_as_the_spec_says_data() {
    QTest::addColumn<bool>("zstd");
    QTest::newRow("zstd (the default)") << true;
    QTest::newRow("uncompressed") << false;
  }
  void chunks_and_indexes_are_laid_out_as_the_spec_says() {
    // 3 channels, 4 KiB chunks, 600 JSON-like messages; channel 3 stops
    // half way, so later chunks have no message index for it. Every field
    // the indexed readers use is read back independently and compared with
    // what was written and with where the records really are.
    QFETCH(bool, zstd);
    std::string bytes;
    McapWriterOptions o;
    o.chunk_size_bytes = 4096;
    if (!zstd) o.compression = McapCompression::none;
    McapWriter w(memory_sink(bytes), "memory", o);
    const auto schema = w.add_schema("S", "jsonschema", "{}");
    const std::uint16_t channels[] = {w.add_channel(schema, "/a", "json"), w.add_channel(schema, "/b", "json"),
                                      w.add_channel(schema, "/c", "json")};
    std::vector<mcap_layout::Message> written;
    std::map<std::uint16_t, std::uint32_t> sequence;
    for (int i = 0; i < 600; ++i) {
      const std::uint16_t ch = channels[i % 3];
      if (ch == channels[2] && i >= 300) continue;
      mcap_layout::Message m{ch, sequence[ch]++, 1'000'000'000 + std::uint64_t(i) * 1'000'000,
                             std::uint64_t(i), "{\"i\":" + std::to_string(i) + R"(,"x":0.5,"status":"ok"})"};
      w.write_message(m.channel, m.log_time, m.publish_time, m.data);
      written.push_back(m);
    }
    QVERIFY(w.finish().ok());
    const mcap_layout::File f = mcap_layout::parse(bytes);
    QVERIFY2(f.error.empty(), f.error.c_str());

    // Every message back, in order, on its channel with its times and payload.
    QCOMPARE(f.messages.size(), written.size());
    for (std::size_t i = 0; i < written.size(); ++i) {
      QCOMPARE(f.messages[i].channel, written[i].channel);
      QCOMPARE(f.messages[i].sequence, written[i].sequence);
      QCOMPARE(f.messages[i].log_time, written[i].log_time);
      QCOMPARE(f.messages[i].publish_time, written[i].publish_time);
      QCOMPARE(f.messages[i].data, written[i].data);
    }

    // Chunks: the compression asked for; closed at the size threshold (all
    // but the last reach it, none by more than one message); CRC of the
    // uncompressed records; time range = their messages' log times.
    QVERIFY2(f.chunks.size() >= 5, qPrintable(QString::number(f.chunks.size())));
    std::uint64_t stored = 0, uncompressed = 0;
    for (std::size_t k = 0; k < f.chunks.size(); ++k) {
      const auto& c = f.chunks[k];
      QCOMPARE(c.compression, std::string(zstd ? "zstd" : ""));
      QCOMPARE(c.records.size(), c.uncompressed_size);
      QCOMPARE(c.uncompressed_crc, mcap_crc32(c.records.data(), c.records.size()));
      QVERIFY(c.uncompressed_size < o.chunk_size_bytes + 128);
      if (k + 1 < f.chunks.size()) QVERIFY(c.uncompressed_size >= o.chunk_size_bytes);
      std::uint64_t lo = UINT64_MAX, hi = 0;
      for (const auto& [ch, list] : c.messages)
        for (const auto& [t, off] : list) lo = std::min(lo, t), hi = std::max(hi, t);
      QCOMPARE(c.start_time, lo);
      QCOMPARE(c.end_time, hi);
      // One message index per channel in the chunk, no more: the same
      // (log time, offset) pairs as the Message records really have.
      QCOMPARE(c.index_entries, c.messages);
      stored += c.records_size;
      uncompressed += c.uncompressed_size;
    }
    QVERIFY(f.chunks.front().messages.count(channels[2]) == 1);
    QVERIFY(f.chunks.back().messages.count(channels[2]) == 0);
    if (zstd)
      QVERIFY2(stored * 3 < uncompressed, qPrintable(QStringLiteral("%1 of %2").arg(stored).arg(uncompressed)));
    else
      QCOMPARE(stored, uncompressed);

    // Summary: one chunk index per chunk, pointing at it and at its message
    // indexes, with its compression and both sizes.
    QCOMPARE(f.chunk_indexes.size(), f.chunks.size());
    for (std::size_t k = 0; k < f.chunks.size(); ++k) {
      const auto& c = f.chunks[k];
      const auto& ci = f.chunk_indexes[k];
      QCOMPARE(ci.chunk_offset, c.offset);
      QCOMPARE(int(static_cast<unsigned char>(bytes[std::size_t(ci.chunk_offset)])), 0x06);
      QCOMPARE(ci.chunk_length, c.length);
      QCOMPARE(ci.start_time, c.start_time);
      QCOMPARE(ci.end_time, c.end_time);
      QCOMPARE(ci.message_index_offsets, c.index_offsets);
      QCOMPARE(ci.message_index_length, c.index_length);
      QCOMPARE(ci.message_index_offsets.begin()->second, c.offset + c.length);  // right after the chunk
      QCOMPARE(ci.compression, c.compression);
      QCOMPARE(ci.compressed_size, c.records_size);
      QCOMPARE(ci.uncompressed_size, c.uncompressed_size);
    }
    QCOMPARE(f.statistics.size(), std::size_t{1});
    const auto& st = f.statistics.front();
    QCOMPARE(st.message_count, std::uint64_t(written.size()));
    QCOMPARE(st.chunk_count, std::uint32_t(f.chunks.size()));
    QCOMPARE(st.schema_count, std::uint16_t{1});
    QCOMPARE(st.channel_count, std::uint32_t{3});
    QCOMPARE(st.start_time, written.front().log_time);
    QCOMPARE(st.end_time, written.back().log_time);
    QCOMPARE(st.channel_counts.at(channels[0]), std::uint64_t(sequence[channels[0]]));
    QCOMPARE(st.channel_counts.at(channels[2]), std::uint64_t{100});

    // Summary offsets: one per group of summary records, each exactly
    // covering the records of its opcode.
    std::set<int> groups;
    for (const auto& g : f.summary_offsets) {
      groups.insert(g.opcode);
      std::uint64_t covered = 0;
      for (const auto& r : f.summary)
        if (r.offset >= g.start && r.offset < g.start + g.length) {
          QCOMPARE(int(r.opcode), int(g.opcode));
          covered += r.length;
        } else {
          QVERIFY(r.opcode != g.opcode);
        }
      QCOMPARE(covered, g.length);
    }
    QCOMPARE(groups, (std::set<int>{0x03, 0x04, 0x08, 0x0B}));

    // CRCs of the data section (everything before DataEnd) and the summary
    // (from its start through the footer's offsets).
    QCOMPARE(f.data_crc, mcap_crc32(bytes.data(), std::size_t(f.data_end_offset)));
    QCOMPARE(f.summary_crc, mcap_crc32(bytes.data() + f.summary_start,
                                       std::size_t(f.footer_offset + 1 + 8 + 16 - f.summary_start)));
  }

  void a_failing_sink_fails_the_writer() {
    // 2 MB of distinct payloads: zstd chunks that still fill the writer's
    // 256 KiB output buffer, so the refused write comes mid-stream, and
    // every call after it is a no-op.
    int calls = 0;
    McapWriter w([&](const std::uint8_t*, std::size_t) { return ++calls > 1000; }, "out.mcap");
    const auto ch = w.add_channel(w.add_schema("S", "E", "{}"), "/t", "json");
    std::uint64_t x = 88172645463325252ull;  // xorshift64: payloads zstd cannot shrink much
    std::string payload(1000, ' ');
    for (int i = 0; i < 2000; ++i) {
      for (char& c : payload) {
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        c = char('a' + x % 26);
      }
      w.write_message(ch, std::uint64_t(i), std::uint64_t(i), payload);
    }
    QVERIFY(w.failed());
    const Status st = w.finish();
    QCOMPARE(calls, 1);
    QVERIFY(!st.ok());
    QCOMPARE(st.error().code, Errc::io_error);
    QVERIFY2(st.error().message.starts_with("out.mcap: write failed"), st.error().message.c_str());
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
    mice[1].max_speed_mps = 1.25;
    RunMcapExporter x(McapWriter(memory_sink(bytes), "memory"), devices, mice, {0, 1});
    for (std::int64_t t_us : {1000, 5000, 9999, 10000, 15000})
      x.add_frame(Frame{t_us, DeviceIndex(t_us % 2), t_us == 9999 ? FrameKind::dropped : FrameKind::motion, 1, 2});
    Step s;
    s.residual_m = {0.0, 0.0};
    s.outlier = {0, 0};
    s.health = {MouseHealth::ok, MouseHealth::ok};
    s.sensor_speed_mps = {0.5, 0.25};
    for (int i = 1; i <= 3; ++i) {
      s.t_s = 0.01 * i;
      if (i == 3) s.health[1] = MouseHealth::saturated, s.coasted = true, s.corrected = true;
      x.add_step(s);
    }
    QVERIFY(x.finish().ok());
    QCOMPARE(x.counts().steps, std::uint64_t{3});
    QCOMPARE(x.counts().mouse_poses, std::uint64_t{6});
    QCOMPARE(x.counts().frame_batches, std::uint64_t{2});
    QCOMPARE(x.counts().frames, std::uint64_t{5});
    // The dropped marker of device 1 (mouse 1) shows in the health messages
    // (read from the decompressed chunks).
    const mcap_layout::File f = mcap_layout::parse(bytes);
    QVERIFY2(f.error.empty(), f.error.c_str());
    QCOMPARE(f.messages.size(), std::size_t{3 + 3 + 3 + 6 + 2});
    const std::string marked =
        R"("index":1,"name":"B","port":"","status":"ok","residual_m":0,"outlier":false,"dropped_count":1)";
    QVERIFY(std::any_of(f.messages.begin(), f.messages.end(),
                        [&](const auto& m) { return m.data.find(marked) != std::string::npos; }));
    // The last step's health: mouse 1 saturated with its reason, its speed
    // against its own limit (the calibration's), and the coasted flag.
    // (Escaped strings: moc misreads raw strings that end in a quote.)
    const std::string saturated =
        "\"index\":1,\"name\":\"B\",\"port\":\"\",\"status\":\"saturated\",\"residual_m\":0,"
        "\"outlier\":false,\"dropped_count\":1,\"reason\":\"" +
        std::string(explain(MouseHealth::saturated)) +
        "\",\"sensor_speed_mps\":0.25,\"max_speed_mps\":1.25}],\"coasted\":true,\"corrected\":true}";
    const std::string first_ok = "\"reason\":\"" + std::string(explain(MouseHealth::ok)) +
                                 "\",\"sensor_speed_mps\":0.5,\"max_speed_mps\":0.7},";
    QCOMPARE(std::count_if(f.messages.begin(), f.messages.end(),
                           [&](const auto& m) { return m.data.find(saturated) != std::string::npos; }),
             1L);
    QCOMPARE(std::count_if(f.messages.begin(), f.messages.end(),
                           [&](const auto& m) { return m.data.find(first_ok) != std::string::npos; }),
             3L);
    QCOMPARE(std::count_if(f.messages.begin(), f.messages.end(),
                           [&](const auto& m) { return m.data.find(R"("coasted":false,"corrected":false})") != std::string::npos; }),
             2L);
  }
};

QTEST_GUILESS_MAIN(TestMcapWriter)
#include "tst_mcap_writer.moc"
