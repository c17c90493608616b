// SPDX-License-Identifier: MIT
// The client side of the remote protocol (odomice/foxglove_decode.hpp): the
// /odomice/frames decoder against the encoder both the server and the MCAP
// export use (round trips for every frame kind and device list), its error
// messages for malformed messages, its bounds, and the message-data /
// advertise / subscribe framing odomice-gui uses. No sockets.
#include <QTest>

#include <limits>
#include <string>
#include <vector>

#include "odomice/foxglove_decode.hpp"
#include "odomice/foxglove_json.hpp"
#include "odomice/remote/channels.hpp"

using namespace odomice;
using namespace odomice::foxglove;

namespace {

std::string encode(std::uint64_t t_ns, const std::vector<DeviceInfo>& devices, const std::vector<Frame>& frames) {
  std::string out;
  append_raw_frames(out, t_ns, devices, frames);
  return out;
}

DeviceInfo device(std::string name, std::string port, std::string node) {
  DeviceInfo d;
  d.name = std::move(name);
  d.port = std::move(port);
  d.node = std::move(node);
  return d;
}

// One test helper for error rows: the decoder's message, or "" when it decoded.
std::string error_of(std::string_view text, const RawFramesLimits& limits = {}) {
  const auto r = decode_raw_frames(text, limits);
  return r ? std::string() : r.error().message;
}

constexpr std::int32_t kI32Min = std::numeric_limits<std::int32_t>::min();
constexpr std::int32_t kI32Max = std::numeric_limits<std::int32_t>::max();
constexpr std::int64_t kI64Min = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kI64Max = std::numeric_limits<std::int64_t>::max();

}  // namespace

Q_DECLARE_METATYPE(std::vector<odomice::DeviceInfo>)
Q_DECLARE_METATYPE(std::vector<odomice::Frame>)

class TestRemoteFrames : public QObject {
  Q_OBJECT

 private slots:
  void round_trip_data() {
    QTest::addColumn<quint64>("t_ns");
    QTest::addColumn<std::vector<DeviceInfo>>("devices");
    QTest::addColumn<std::vector<Frame>>("frames");
    const std::vector<DeviceInfo> two{device("Genius Laser Mouse", "usb-0000:00:14.0-1", "/dev/input/event5"),
                                      device("Logitech \"G\" \\ M100\n", "usb-0000:00:14.0-2", "")};
    QTest::newRow("no devices, no frames (an idle batch before any device)")
        << quint64(0) << std::vector<DeviceInfo>{} << std::vector<Frame>{};
    QTest::newRow("device list only (idle batch)") << quint64(12'349'000'000) << two << std::vector<Frame>{};
    QTest::newRow("every kind") << quint64(12'349'000'000) << two
                                << std::vector<Frame>{{12'341'000, 0, FrameKind::motion, 3, -12},
                                                      {12'342'000, 1, FrameKind::dropped, 0, 0},
                                                      {12'343'000, 1, FrameKind::device_removed, 0, 0},
                                                      {12'349'000, 1, FrameKind::device_added, 0, 0}};
    QTest::newRow("extreme values")
        << std::numeric_limits<quint64>::max() << two
        << std::vector<Frame>{{kI64Min, 0, FrameKind::motion, kI32Min, kI32Max},
                              {kI64Max, 1, FrameKind::motion, kI32Max, kI32Min}, {-1, 0, FrameKind::motion, 0, 0}};
    std::vector<DeviceInfo> many;
    std::vector<Frame> frames;
    for (int i = 0; i < 256; ++i) {
      many.push_back(device("mouse \xC3\xA9 " + std::to_string(i), "usb-" + std::to_string(i),
                            "/dev/input/event" + std::to_string(i)));
      frames.push_back({1000 * i, DeviceIndex(i), FrameKind::motion, i, -i});
    }
    QTest::newRow("256 devices (the limit)") << quint64(999'999'999) << many << frames;
  }
  void round_trip() {
    QFETCH(quint64, t_ns);
    QFETCH(std::vector<DeviceInfo>, devices);
    QFETCH(std::vector<Frame>, frames);
    const std::string text = encode(t_ns, devices, frames);
    const auto r = decode_raw_frames(text);
    QVERIFY2(r.ok(), r ? "" : r.error().message.c_str());
    QCOMPARE(r->t_ns, t_ns);
    QCOMPARE(r->devices.size(), devices.size());
    for (std::size_t i = 0; i < devices.size(); ++i) {
      QCOMPARE(r->devices[i].name, devices[i].name);
      QCOMPARE(r->devices[i].port, devices[i].port);
      QCOMPARE(r->devices[i].node, devices[i].node);
      QCOMPARE(r->devices[i].phys, devices[i].port);  // the documented stand-in
    }
    QVERIFY(r->frames == frames);
    // And the same bytes again: what the GUI decodes, the server sent.
    QCOMPARE(encode(r->t_ns, r->devices, r->frames), text);
  }

  // The server's own encoding (odomice_remote) decodes too.
  void server_encoding_decodes() {
    const std::vector<DeviceInfo> devices{device("m0", "usb-1", "/dev/input/event3")};
    const Frame frames[] = {{1000, 0, FrameKind::motion, 3, -4}, {3000, 0, FrameKind::dropped, 0, 0}};
    const auto r = decode_raw_frames(remote::encode_frames(3000, devices, frames, 2));
    QVERIFY(r.ok());
    QCOMPARE(r->t_ns, quint64(3'000'000));
    QVERIFY(r->frames == std::vector<Frame>(std::begin(frames), std::end(frames)));
  }

  // /odomice/stats: the documented example's bytes (disconnected clients left out).
  void server_stats_bytes() {
    std::vector<remote::ClientStats> clients(2);
    clients[0].id = 1;
    clients[1].id = 2;
    clients[1].connected = false;
    QCOMPARE(remote::encode_stats(12'400'000'000, clients),
             std::string(R"({"timestamp":{"sec":12,"nsec":400000000},"clients":[{"id":1,"queued":0,"dropped_messages":0}]})"));
  }

  // The documented example, keys in another order, and unknown keys anywhere.
  void lenient_where_the_schema_allows() {
    const auto doc = decode_raw_frames(
        R"({"timestamp":{"sec":12,"nsec":349000000},"devices":[{"index":0,"name":"Genius Laser Mouse","port":"usb-0000:00:14.0-1","node":"/dev/input/event5"}],"frames":[{"t_us":12341000,"device":0,"kind":"motion","dx":3,"dy":-12}]})");
    QVERIFY(doc.ok());
    QCOMPARE(doc->frames.at(0).dy, -12);
    const auto shuffled = decode_raw_frames(
        R"( { "frames" : [ {"dy":2,"future":{"a":[1,{"b":null}]},"dx":1,"kind":"added","device":1,"t_us":5} ],)"
        R"("version":[[[]]], "devices":[{"node":"n0","port":"p0","name":"a","index":0,"x":true},)"
        R"({"index":1,"name":"b","port":"p1","node":"n1"}],"timestamp":{"nsec":7,"sec":1,"zone":"utc"}} )");
    QVERIFY2(shuffled.ok(), shuffled ? "" : shuffled.error().message.c_str());
    QCOMPARE(shuffled->t_ns, quint64(1'000'000'007));
    QCOMPARE(shuffled->devices.at(1).name, std::string("b"));
    QCOMPARE(shuffled->frames.at(0).kind, FrameKind::device_added);
    QCOMPARE(shuffled->frames.at(0).device, DeviceIndex(1));
  }

  void malformed_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("message");  // the whole message
    const QByteArray ts = R"("timestamp":{"sec":1,"nsec":0})";
    const QByteArray dev = R"("devices":[{"index":0,"name":"a","port":"p","node":"n"}])";
    const auto frame = [&](const QByteArray& f) { return "{" + ts + "," + dev + R"(,"frames":[)" + f + "]}"; };
    QTest::newRow("not JSON") << QByteArray("{\"timestamp\":") << QStringLiteral("RawFrames: not valid JSON (near byte 13 of 13)");
    QTest::newRow("empty") << QByteArray() << QStringLiteral("RawFrames: not valid JSON (near byte 0 of 0)");
    QTest::newRow("trailing bytes") << frame("") + "x" << QStringLiteral("RawFrames: not valid JSON (near byte 102 of 102)");
    QTest::newRow("invalid UTF-8") << QByteArray("{\"x\":\"\xff\"}") << QStringLiteral("RawFrames: not valid JSON (near byte 7 of 9)");
    QTest::newRow("not an object") << QByteArray("[1]") << QStringLiteral("RawFrames: message: expected an object, got an array");
    QTest::newRow("missing keys") << QByteArray(R"({"frames":[]})")
                                  << QStringLiteral("RawFrames: missing \"timestamp\" \"devices\"");
    QTest::newRow("timestamp missing nsec") << "{" + QByteArray(R"("timestamp":{"sec":1},)") + dev + R"(,"frames":[]})"
                                            << QStringLiteral("RawFrames: timestamp: missing \"nsec\"");
    QTest::newRow("nsec out of range") << "{" + QByteArray(R"("timestamp":{"sec":1,"nsec":1000000000},)") + dev + R"(,"frames":[]})"
                                       << QStringLiteral("RawFrames: timestamp.nsec: 1000000000 is outside [0, 999999999]");
    QTest::newRow("sec negative") << QByteArray(R"({"timestamp":{"sec":-1,"nsec":0}})")
                                  << QStringLiteral("RawFrames: timestamp.sec: -1 is outside [0, 2^63)");
    QTest::newRow("timestamp beyond u64 ns") << QByteArray(R"({"timestamp":{"sec":18446744073,"nsec":709551616}})")
                                             << QStringLiteral("RawFrames: timestamp: beyond 2^64 ns");
    QTest::newRow("devices not an array") << "{" + ts + R"(,"devices":{}})"
                                          << QStringLiteral("RawFrames: devices: expected an array, got an object");
    QTest::newRow("device missing node") << "{" + ts + R"(,"devices":[{"index":0,"name":"a","port":"p"}],"frames":[]})"
                                         << QStringLiteral("RawFrames: devices[0]: missing \"node\"");
    QTest::newRow("device name a number") << "{" + ts + R"(,"devices":[{"index":0,"name":5}]})"
                                          << QStringLiteral("RawFrames: devices[0].name: expected a string, got an integer");
    QTest::newRow("device index not its position")
        << "{" + ts + R"(,"devices":[{"index":1,"name":"a","port":"p","node":"n"}]})"
        << QStringLiteral("RawFrames: devices[0].index: expected 0 (its position in the list), got 1");
    QTest::newRow("frame missing dy") << frame(R"({"t_us":1,"device":0,"kind":"motion","dx":1})")
                                      << QStringLiteral("RawFrames: frames[0]: missing \"dy\"");
    QTest::newRow("frame device out of range")
        << frame(R"({"t_us":1,"device":0,"kind":"motion","dx":1,"dy":1},{"t_us":2,"device":1,"kind":"motion","dx":1,"dy":1})")
        << QStringLiteral("RawFrames: frames[1].device: 1 is not an index of devices (1 listed)");
    QTest::newRow("frame device beyond u16") << frame(R"({"t_us":1,"device":65536})")
                                             << QStringLiteral("RawFrames: frames[0].device: 65536 is outside [0, 65535]");
    QTest::newRow("frame device negative") << frame(R"({"device":-1})")
                                           << QStringLiteral("RawFrames: frames[0].device: -1 is outside [0, 65535]");
    QTest::newRow("dx beyond int32") << frame(R"({"dx":2147483648})")
                                     << QStringLiteral("RawFrames: frames[0].dx: 2147483648 is outside int32");
    QTest::newRow("t_us beyond int64") << frame(R"({"t_us":9223372036854775808})")
                                       << QStringLiteral("RawFrames: frames[0].t_us: a number beyond int64 is outside int64");
    QTest::newRow("dy fractional") << frame(R"({"dy":1.5})")
                                   << QStringLiteral("RawFrames: frames[0].dy: expected an integer, got the number '1.5'");
    QTest::newRow("t_us a string") << frame(R"({"t_us":"1"})")
                                   << QStringLiteral("RawFrames: frames[0].t_us: expected an integer, got a string");
    QTest::newRow("kind unknown") << frame(R"({"kind":"jump\u0001"})")
                                  << QStringLiteral("RawFrames: frames[0].kind: expected motion, dropped, added or removed, got 'jump?'");
    QTest::newRow("kind null") << frame(R"({"kind":null})")
                               << QStringLiteral("RawFrames: frames[0].kind: expected a string, got null");
    QTest::newRow("frame not an object") << frame("7") << QStringLiteral("RawFrames: frames[0]: expected an object, got an integer");
  }
  void malformed() {
    QFETCH(QByteArray, text);
    QFETCH(QString, message);
    const auto r = decode_raw_frames(std::string_view(text.constData(), std::size_t(text.size())));
    QVERIFY(!r.ok());
    QCOMPARE(QString::fromStdString(r.error().message), message);
    QCOMPARE(r.error().code, Errc::parse_error);
  }

  // Limits are checked while parsing, before anything is sized from the
  // input: a million frames stop at the limit, a 16 MiB + 1 message is
  // refused unread, a long name stops at its limit.
  void bounded() {
    RawFramesLimits small;
    small.max_frames = 3;
    small.max_devices = 2;
    small.max_string_bytes = 8;
    small.max_bytes = 4096;
    const std::vector<DeviceInfo> three{device("a", "p", "n"), device("b", "p", "n"), device("c", "p", "n")};
    QCOMPARE(error_of(encode(0, three, {}), small), std::string("RawFrames: devices: more than 2"));
    const std::vector<Frame> four(4, Frame{1, 0, FrameKind::motion, 1, 1});
    QCOMPARE(error_of(encode(0, {three[0]}, four), small), std::string("RawFrames: frames: more than 3"));
    QCOMPARE(error_of(encode(0, {device("123456789", "p", "n")}, {}), small),
             std::string("RawFrames: devices[0].name: longer than 8 bytes"));
    QCOMPARE(error_of(std::string(4097, ' '), small),
             std::string("RawFrames: message of 4097 bytes exceeds the limit of 4096 bytes"));

    // The defaults: a huge array fails at max_frames + 1 with the limit named.
    std::string huge = R"({"timestamp":{"sec":0,"nsec":0},"frames":[)";
    const std::string f = R"({"t_us":1,"device":0,"kind":"motion","dx":1,"dy":1},)";
    while (huge.size() + f.size() < RawFramesLimits{}.max_bytes) huge += f;
    huge += "]}";
    QCOMPARE(error_of(huge), "RawFrames: frames: more than " + std::to_string(RawFramesLimits{}.max_frames));
    QVERIFY(error_of(std::string(RawFramesLimits{}.max_bytes + 1, '[')).find("exceeds the limit") != std::string::npos);
    // Deep nesting inside an unknown key costs no recursion.
    const std::string deep = R"({"x":)" + std::string(100'000, '[') + std::string(100'000, ']') +
                             R"(,"timestamp":{"sec":0,"nsec":0},"devices":[],"frames":[]})";
    QCOMPARE(error_of(deep), std::string());
  }

  void message_data() {
    std::string bin = "\x01";
    bin += std::string("\x04\x03\x02\x01", 4);
    bin += std::string("\x08\x07\x06\x05\x04\x03\x02\x81", 8);
    bin += "{}";
    const auto m = decode_message_data(bin);
    QVERIFY(m.has_value());
    QCOMPARE(m->subscription_id, 0x01020304u);
    QCOMPARE(m->log_time_ns, quint64(0x8102030405060708ull));
    QCOMPARE(std::string(m->payload), std::string("{}"));
    QVERIFY(!decode_message_data(bin.substr(0, 12)).has_value());
    bin[0] = '\x02';
    QVERIFY(!decode_message_data(bin).has_value());
  }

  void advertise_and_subscribe() {
    const std::string adv =
        R"({"op":"advertise","channels":[{"id":1,"topic":"/odomice/pose"},{"id":"x","topic":"/odomice/frames"},)"
        R"({"id":4,"topic":"/odomice/frames","encoding":"json"}]})";
    QCOMPARE(advertised_channel_id(adv, kFramesTopic), std::optional<std::uint32_t>(4));
    QCOMPARE(advertised_channel_id(adv, kPoseTopic), std::optional<std::uint32_t>(1));
    QVERIFY(!advertised_channel_id(adv, kStatsTopic));
    QVERIFY(!advertised_channel_id(R"({"op":"serverInfo","channels":[{"id":4,"topic":"/odomice/frames"}]})", kFramesTopic));
    QVERIFY(!advertised_channel_id("{", kFramesTopic));
    QVERIFY(!advertised_channel_id(R"({"op":"advertise","channels":[{"id":4294967296,"topic":"/odomice/frames"}]})",
                                   kFramesTopic));
    // What odomice-gui has always sent (Qt's compact JSON, keys sorted).
    QCOMPARE(subscribe_message(1, 4), std::string(R"({"op":"subscribe","subscriptions":[{"channelId":4,"id":1}]})"));
  }

  void frame_kind_names() {
    for (FrameKind k : {FrameKind::motion, FrameKind::dropped, FrameKind::device_added, FrameKind::device_removed})
      QCOMPARE(frame_kind_from_name(frame_kind_name(k)), std::optional<FrameKind>(k));
    QCOMPARE(frame_kind_name(FrameKind::device_added), kKindAdded);
    QVERIFY(!frame_kind_from_name("device_added"));  // to_string(FrameKind)'s name is not the wire's
  }
};

QTEST_GUILESS_MAIN(TestRemoteFrames)
#include "tst_remote_frames.moc"
