// SPDX-License-Identifier: MIT
// Tests of the PS/2-emulation fallback (/dev/input/mouseN): the packet
// parser on byte tables, and Ps2Source reading through a pipe the test feeds.
#include <QTest>

#include <fcntl.h>
#include <unistd.h>

#include <vector>

#include "odomice/ps2_mouse.hpp"

using namespace odomice;

Q_DECLARE_METATYPE(std::vector<std::uint8_t>)
Q_DECLARE_METATYPE(std::vector<Ps2Packet>)

namespace {

// The 3 bytes mousedev sends for a motion (PS/2: y grows away from the user).
std::vector<std::uint8_t> packet(int dx, int dy_up, std::uint8_t buttons = 0) {
  std::uint8_t head = 0x08 | (buttons & 0x07);
  if (dx < 0) head |= 0x10;
  if (dy_up < 0) head |= 0x20;
  return {head, static_cast<std::uint8_t>(dx & 0xff), static_cast<std::uint8_t>(dy_up & 0xff)};
}

std::vector<std::uint8_t> cat(std::initializer_list<std::vector<std::uint8_t>> parts) {
  std::vector<std::uint8_t> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace

class TestPs2Mouse : public QObject {
  Q_OBJECT
 private slots:
  void parser_data() {
    QTest::addColumn<std::vector<std::uint8_t>>("bytes");
    QTest::addColumn<std::vector<Ps2Packet>>("expected");
    QTest::addColumn<int>("skipped");
    // REL_Y = −(PS/2 dy): moving the mouse away from the user is REL_Y < 0.
    QTest::newRow("right and away") << packet(5, 3) << std::vector<Ps2Packet>{{0, 5, -3, false}} << 0;
    QTest::newRow("left and toward") << packet(-7, -2) << std::vector<Ps2Packet>{{0, -7, 2, false}} << 0;
    QTest::newRow("9-bit extremes") << cat({packet(-256, 255), packet(255, -256)})
                                    << std::vector<Ps2Packet>{{0, -256, -255, false}, {0, 255, 256, false}} << 0;
    QTest::newRow("buttons") << packet(0, 0, 0x05) << std::vector<Ps2Packet>{{0x05, 0, 0, false}} << 0;
    QTest::newRow("overflow flagged") << std::vector<std::uint8_t>{0x48, 0x10, 0x00}
                                      << std::vector<Ps2Packet>{{0, 16, 0, true}} << 0;
    // Bytes without the always-one bit are not packet starts: skipped
    // until one is (here: 2 garbage bytes before a packet).
    QTest::newRow("resync") << cat({{0x00, 0x07}, packet(1, 1)}) << std::vector<Ps2Packet>{{0, 1, -1, false}} << 2;
  }
  void parser() {
    QFETCH(std::vector<std::uint8_t>, bytes);
    QFETCH(std::vector<Ps2Packet>, expected);
    QFETCH(int, skipped);
    Ps2Parser parser;
    std::vector<Ps2Packet> got;
    parser.feed(bytes, got);
    QCOMPARE(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      QCOMPARE(got[i].rel_x, expected[i].rel_x);
      QCOMPARE(got[i].rel_y, expected[i].rel_y);
      QCOMPARE(got[i].buttons, expected[i].buttons);
      QCOMPARE(got[i].overflow, expected[i].overflow);
    }
    QCOMPARE(parser.skipped_bytes(), std::uint64_t(skipped));
  }

  void packets_split_across_reads() {
    Ps2Parser parser;
    std::vector<Ps2Packet> got;
    const auto bytes = cat({packet(3, 4), packet(-9, 1)});
    for (const std::uint8_t b : bytes) parser.feed(std::span<const std::uint8_t>(&b, 1), got);
    QCOMPARE(got.size(), std::size_t{2});
    QCOMPARE(got[1].rel_x, -9);
    QCOMPARE(got[1].rel_y, -1);
  }

  void source_through_a_pipe() {
    int fds[2];
    QCOMPARE(::pipe2(fds, O_CLOEXEC), 0);
    DeviceInfo info;
    info.node = "/dev/input/mouse0";
    auto source = Ps2Source::from_fd(fds[0], info);
    QCOMPARE(source->devices().size(), std::size_t{1});

    // 200 packets with known sums, an overflow in the middle, then EOF.
    std::int64_t sum_x = 0, sum_y = 0;
    std::vector<std::uint8_t> bytes;
    for (int k = 0; k < 200; ++k) {
      const int dx = (k * 37) % 101 - 50, dy_up = (k * 53) % 61 - 30;
      const auto p = packet(dx, dy_up);
      bytes.insert(bytes.end(), p.begin(), p.end());
      if (dx != 0 || dy_up != 0) {
        sum_x += dx;
        sum_y -= dy_up;
      }
      if (k == 100) bytes.insert(bytes.end(), {0x88, 0x00, 0x00});  // Y overflow
    }
    QCOMPARE(::write(fds[1], bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    ::close(fds[1]);

    std::vector<Frame> frames, buf(64);
    for (int i = 0; i < 1000 && !source->at_end(); ++i) {
      auto n = source->read(buf);
      QVERIFY(n.ok());
      frames.insert(frames.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(*n));
    }
    QVERIFY(source->at_end());
    std::int64_t got_x = 0, got_y = 0;
    std::size_t dropped = 0;
    for (const auto& f : frames) {
      got_x += f.dx;
      got_y += f.dy;
      if (f.kind == FrameKind::dropped) ++dropped;
      QVERIFY(f.device == 0);
    }
    QCOMPARE(got_x, sum_x);  // exact: integer counts, nothing lost in the pipe
    QCOMPARE(got_y, sum_y);
    QCOMPARE(dropped, std::size_t{1});
    QCOMPARE(frames.back().kind, FrameKind::device_removed);  // EOF = unplugged
    for (std::size_t i = 1; i < frames.size(); ++i) QVERIFY(frames[i].t_us >= frames[i - 1].t_us);
  }

  void open_missing_node_is_not_found() {
    auto s = Ps2Source::open("/nonexistent/mouse9");
    QVERIFY(!s.ok());
    QCOMPARE(s.error().code, Errc::not_found);
    QVERIFY(s.error().message.starts_with("/nonexistent/mouse9: "));
  }
};

QTEST_GUILESS_MAIN(TestPs2Mouse)
#include "tst_ps2_mouse.moc"
