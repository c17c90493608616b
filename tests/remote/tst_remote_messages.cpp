// SPDX-License-Identifier: MIT
// Unit tests of the remote stream's pure parts (no sockets): the client
// message parser, the channel encoders, the documented schemas, and the
// replay of the fuzz corpus / crash reproducers through the parser contract.
#include <QDir>
#include <QFile>
#include <QTest>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "odomice/remote/channels.hpp"
#include "odomice/remote/client_message.hpp"
#include "remote_message_contract.hpp"

using odomice::Errc;
using odomice::remote::ClientMessage;
using odomice::remote::MessageType;
using odomice::remote::parse_client_message;

Q_DECLARE_METATYPE(odomice::remote::MessageType)

namespace {

// "subscribe:N", "unsubscribe:N", "refused:<op>" or "error:<errc>".
QString outcome(const QByteArray& data, MessageType type, QString* message = nullptr) {
  const auto parsed = parse_client_message(std::string_view(data.constData(), static_cast<std::size_t>(data.size())), type);
  if (!parsed) {
    if (message) *message = QString::fromStdString(parsed.error().message);
    return QStringLiteral("error:") + QString::fromLatin1(odomice::to_string(parsed.error().code));
  }
  switch (parsed->kind) {
    case ClientMessage::Kind::subscribe:
      return QStringLiteral("subscribe:%1").arg(parsed->subscriptions.size());
    case ClientMessage::Kind::unsubscribe:
      return QStringLiteral("unsubscribe:%1").arg(parsed->subscription_ids.size());
    case ClientMessage::Kind::refused:
      return QStringLiteral("refused:") + QString::fromStdString(parsed->op);
  }
  return {};
}

}  // namespace

class TestRemoteMessages : public QObject {
  Q_OBJECT

 private slots:
  void parse_data() {
    QTest::addColumn<QByteArray>("data");
    QTest::addColumn<MessageType>("type");
    QTest::addColumn<QString>("expected");
    QTest::addColumn<QString>("message_part");  // in the error message ("" for successes)
    const auto text = MessageType::text;
    const auto binary = MessageType::binary;
    QTest::newRow("subscribe") << QByteArray(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":1},{"id":4294967295,"channelId":5}]})")
                               << text << QStringLiteral("subscribe:2") << QString();
    QTest::newRow("subscribe, extra keys ignored") << QByteArray(R"({"op":"subscribe","x":[1],"subscriptions":[{"id":3,"channelId":1,"y":null}]})")
                                                   << text << QStringLiteral("subscribe:1") << QString();
    QTest::newRow("subscribe, none") << QByteArray(R"({"op":"subscribe","subscriptions":[]})") << text
                                     << QStringLiteral("subscribe:0") << QString();
    QTest::newRow("unsubscribe") << QByteArray(R"({"op":"unsubscribe","subscriptionIds":[1,2,3]})") << text
                                 << QStringLiteral("unsubscribe:3") << QString();
    QTest::newRow("id over u32") << QByteArray(R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})")
                                 << text << QStringLiteral("error:parse_error") << QStringLiteral("subscriptions[0].id");
    QTest::newRow("negative channel") << QByteArray(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":-1}]})")
                                      << text << QStringLiteral("error:parse_error") << QStringLiteral("subscriptions[0].channelId");
    QTest::newRow("fractional id") << QByteArray(R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})")
                                   << text << QStringLiteral("error:parse_error") << QStringLiteral(".id");
    QTest::newRow("id as string") << QByteArray(R"({"op":"unsubscribe","subscriptionIds":["1"]})") << text
                                  << QStringLiteral("error:parse_error") << QStringLiteral("subscriptionIds[0]");
    QTest::newRow("subscriptions not array") << QByteArray(R"({"op":"subscribe","subscriptions":{}})") << text
                                             << QStringLiteral("error:parse_error") << QStringLiteral("\"subscriptions\"");
    QTest::newRow("entry not object") << QByteArray(R"({"op":"subscribe","subscriptions":[7]})") << text
                                      << QStringLiteral("error:parse_error") << QStringLiteral("expected an object");
    QTest::newRow("not json") << QByteArray("{op: subscribe") << text << QStringLiteral("error:parse_error")
                              << QStringLiteral("not valid JSON");
    QTest::newRow("empty text") << QByteArray() << text << QStringLiteral("error:parse_error") << QStringLiteral("not valid JSON");
    QTest::newRow("array") << QByteArray("[]") << text << QStringLiteral("error:parse_error") << QStringLiteral("JSON object");
    QTest::newRow("op missing") << QByteArray(R"({"subscriptions":[]})") << text << QStringLiteral("error:parse_error")
                                << QStringLiteral("\"op\"");
    QTest::newRow("op not string") << QByteArray(R"({"op":1})") << text << QStringLiteral("error:parse_error")
                                   << QStringLiteral("\"op\"");
    QTest::newRow("unknown op") << QByteArray(R"({"op":"reboot"})") << text << QStringLiteral("error:unsupported")
                                << QStringLiteral("unknown op 'reboot'");
    QTest::newRow("unknown op, control bytes quoted safely") << QByteArray("{\"op\":\"a\\u0001\\nb\"}") << text
                                                             << QStringLiteral("error:unsupported") << QStringLiteral("'a??b'");
    QTest::newRow("client advertise") << QByteArray(R"({"op":"advertise","channels":[]})") << text
                                      << QStringLiteral("refused:advertise") << QString();
    QTest::newRow("set parameters") << QByteArray(R"({"op":"setParameters","parameters":[]})") << text
                                    << QStringLiteral("refused:setParameters") << QString();
    QTest::newRow("fetch asset") << QByteArray(R"({"op":"fetchAsset","uri":"file:///etc/passwd","requestId":1})") << text
                                 << QStringLiteral("refused:fetchAsset") << QString();
    QTest::newRow("binary publish") << QByteArray("\x01\x01\x00\x00\x00{}", 7) << binary
                                    << QStringLiteral("refused:clientMessageData") << QString();
    QTest::newRow("binary service call") << QByteArray("\x02", 1) << binary << QStringLiteral("refused:serviceCallRequest")
                                         << QString();
    QTest::newRow("binary garbage") << QByteArray("\x7f\xff", 2) << binary << QStringLiteral("error:unsupported")
                                    << QStringLiteral("opcode 0x7f");
    QTest::newRow("binary empty") << QByteArray() << binary << QStringLiteral("error:parse_error")
                                  << QStringLiteral("empty binary");
    QTest::newRow("json sent as binary") << QByteArray(R"({"op":"subscribe","subscriptions":[]})") << binary
                                         << QStringLiteral("error:unsupported") << QStringLiteral("opcode 0x7b");
    QByteArray big = R"({"op":"subscribe","subscriptions":[],"pad":")" + QByteArray(64 * 1024, 'x') + "\"}";
    QTest::newRow("oversized") << big << text << QStringLiteral("error:invalid_argument")
                               << QStringLiteral("exceeds the limit of 65536 bytes");
    QByteArray many = R"({"op":"unsubscribe","subscriptionIds":[0)";
    for (int i = 0; i < 1024; ++i) many += ",1";
    QTest::newRow("too many ids") << many + "]}" << text << QStringLiteral("error:parse_error")
                                  << QStringLiteral("more than 1024");
    QTest::newRow("deep nesting") << QByteArray(20000, '[') << text << QStringLiteral("error:parse_error")
                                  << QStringLiteral("not valid JSON");
  }
  void parse() {
    QFETCH(QByteArray, data);
    QFETCH(MessageType, type);
    QFETCH(QString, expected);
    QFETCH(QString, message_part);
    QString message;
    QCOMPARE(outcome(data, type, &message), expected);
    if (!message_part.isEmpty())
      QVERIFY2(message.contains(message_part), qPrintable(message));
    const std::string broken = odomice::remote::testing::check_client_message_contract(
        std::string_view(data.constData(), static_cast<std::size_t>(data.size())), type);
    QVERIFY2(broken.empty(), broken.c_str());
  }

  void subscribe_fields() {
    const auto parsed = parse_client_message(R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":3}]})");
    QVERIFY(parsed.ok());
    QCOMPARE(parsed->subscriptions.at(0).id, 7u);
    QCOMPARE(parsed->subscriptions.at(0).channel_id, 3u);
  }

  // The pose travels as exact doubles (17 digits) and the heading as the
  // quaternion about z: 2·atan2(z, w) gives φ back within a few ulp.
  void pose_and_transform() {
    odomice::Step step;
    step.t_s = 12.345678;
    step.pose = {0.1234567890123456789, -2.5, 2.9};
    const auto pose = nlohmann::json::parse(odomice::remote::encode_pose(step));
    QCOMPARE(pose["frame_id"].get<std::string>(), std::string("world"));
    QCOMPARE(pose["timestamp"]["sec"].get<int>(), 12);
    QCOMPARE(pose["timestamp"]["nsec"].get<int>(), 345678000);
    QCOMPARE(pose["pose"]["position"]["x"].get<double>(), step.pose.x_m);  // exact
    QCOMPARE(pose["pose"]["position"]["y"].get<double>(), -2.5);
    const auto& q = pose["pose"]["orientation"];
    QCOMPARE(q["x"].get<double>(), 0.0);
    const double phi = 2 * std::atan2(q["z"].get<double>(), q["w"].get<double>());
    QVERIFY(std::abs(phi - 2.9) < 1e-15);
    const auto tf = nlohmann::json::parse(odomice::remote::encode_transform(step));
    QCOMPARE(tf["parent_frame_id"].get<std::string>(), std::string("world"));
    QCOMPARE(tf["child_frame_id"].get<std::string>(), std::string("robot"));
    QCOMPARE(tf["translation"]["x"].get<double>(), step.pose.x_m);
    QCOMPARE(tf["rotation"]["w"].get<double>(), q["w"].get<double>());
  }

  void health_and_frames() {
    odomice::Step step;
    step.t_s = 1.0;
    step.health = {odomice::MouseHealth::ok, odomice::MouseHealth::outlier, odomice::MouseHealth::removed};
    step.residual_m = {1e-5, 0.02, std::numeric_limits<double>::quiet_NaN()};
    step.outlier = {0, 1, 0};
    const auto h = nlohmann::json::parse(odomice::remote::encode_health(
        step, {{"A", "usb-1"}, {"B \"quoted\"", "usb-2"}, {"C\xff", "usb-3"}}, {0, 2, 5}));
    QCOMPARE(h["mice"].size(), std::size_t(3));
    QCOMPARE(h["mice"][1]["status"].get<std::string>(), std::string("outlier"));
    QCOMPARE(h["mice"][1]["outlier"].get<bool>(), true);
    QCOMPARE(h["mice"][1]["name"].get<std::string>(), std::string("B \"quoted\""));
    QCOMPARE(h["mice"][1]["dropped_count"].get<int>(), 2);
    QCOMPARE(h["mice"][2]["status"].get<std::string>(), std::string("removed"));
    QCOMPARE(h["mice"][2]["residual_m"].get<double>(), 0.0);  // NaN is not JSON
    QCOMPARE(h["mice"][2]["name"].get<std::string>(), std::string("C\xef\xbf\xbd"));  // bad UTF-8 replaced
    // The added fields: the reason in words, the speeds (a Step without
    // sensor speeds gives 0), the default limit, and the coasted flag.
    QCOMPARE(h["mice"][1]["reason"].get<std::string>(), std::string(odomice::explain(odomice::MouseHealth::outlier)));
    QCOMPARE(h["mice"][0]["sensor_speed_mps"].get<double>(), 0.0);
    QCOMPARE(h["mice"][2]["max_speed_mps"].get<double>(), odomice::kDefaultMaxSensorSpeedMps);
    QCOMPARE(h["coasted"].get<bool>(), false);

    // Every state has its word and its reason; speeds and limits per mouse.
    step.health = {odomice::MouseHealth::silent, odomice::MouseHealth::saturated, odomice::MouseHealth::noisy};
    step.sensor_speed_mps = {0.31, 0.93, std::numeric_limits<double>::infinity()};
    step.coasted = true;
    const auto c = nlohmann::json::parse(odomice::remote::encode_health(
        step, {{"A", "usb-1", 0.7}, {"B", "usb-2", 0.8}, {"C", "usb-3", 1.5}}, {0, 0, 0}));
    QCOMPARE(c["coasted"].get<bool>(), true);
    const char* words[] = {"silent", "saturated", "noisy"};
    for (std::size_t i = 0; i < 3; ++i) {
      QCOMPARE(c["mice"][i]["status"].get<std::string>(), std::string(words[i]));
      QCOMPARE(c["mice"][i]["reason"].get<std::string>(), std::string(odomice::explain(step.health[i])));
    }
    QCOMPARE(c["mice"][1]["sensor_speed_mps"].get<double>(), 0.93);
    QCOMPARE(c["mice"][1]["max_speed_mps"].get<double>(), 0.8);
    QCOMPARE(c["mice"][2]["sensor_speed_mps"].get<double>(), 0.0);  // not finite: 0 (JSON has no inf)
    QCOMPARE(c["corrected"].get<bool>(), false);  // step.corrected
    step.corrected = true;
    QCOMPARE(nlohmann::json::parse(odomice::remote::encode_health(step, {{"A", "usb-1", 0.7}}, {0}))["corrected"].get<bool>(),
             true);
    // A thinned stream says whether any step since its last message corrected.
    step.corrected = false;
    QCOMPARE(nlohmann::json::parse(odomice::remote::encode_health(step, {{"A", "usb-1", 0.7}}, {0}, true))["corrected"].get<bool>(),
             true);

    std::vector<odomice::DeviceInfo> devices(2);
    devices[0].name = "m0";
    devices[0].port = "usb-1";
    devices[1].node = "/dev/input/event7";
    const odomice::Frame frames[] = {{1000, 0, odomice::FrameKind::motion, 3, -4},
                                     {2000, 1, odomice::FrameKind::dropped, 0, 0},
                                     {3000, 1, odomice::FrameKind::device_removed, 0, 0}};
    const auto f = nlohmann::json::parse(odomice::remote::encode_frames(3000, devices, frames, 3));
    QCOMPARE(f["timestamp"]["nsec"].get<int>(), 3000000);
    QCOMPARE(f["devices"][1]["node"].get<std::string>(), std::string("/dev/input/event7"));
    QCOMPARE(f["devices"][1]["index"].get<int>(), 1);
    QCOMPARE(f["frames"][0]["dy"].get<int>(), -4);
    QCOMPARE(f["frames"][1]["kind"].get<std::string>(), std::string("dropped"));
    QCOMPARE(f["frames"][2]["kind"].get<std::string>(), std::string("removed"));
  }

  // docs/remote-protocol.md is the clients' contract: it must quote every
  // advertised schema verbatim, and each schema must be JSON titled by its name.
  void documented_schemas() {
    QFile doc(QStringLiteral(ODOMICE_DOCS_DIR "/remote-protocol.md"));
    QVERIFY(doc.open(QIODevice::ReadOnly));
    const QByteArray text = doc.readAll();
    QCOMPARE(odomice::remote::channel_specs().size(), odomice::remote::kChannelCount);
    for (const auto& c : odomice::remote::channel_specs()) {
      const QByteArray schema(c.schema.data(), static_cast<qsizetype>(c.schema.size()));
      QVERIFY2(text.contains(schema), c.schema_name.data());
      QVERIFY2(text.contains(QByteArray("`") + QByteArray(c.topic.data(), static_cast<qsizetype>(c.topic.size())) + "`"),
               c.topic.data());
      const auto parsed = nlohmann::json::parse(c.schema, nullptr, false);
      QVERIFY2(!parsed.is_discarded(), c.schema_name.data());
      QCOMPARE(parsed["title"].get<std::string>(), std::string(c.schema_name));
    }
  }

  // The protocol doc's health example is what the encoder writes for it, and
  // every field the encoder writes is a property of the advertised schema
  // (a strict client validating against it would reject anything else).
  void health_example_and_schema_agree() {
    odomice::Step step;
    step.t_s = 12.4;
    step.health = {odomice::MouseHealth::ok, odomice::MouseHealth::silent};
    step.residual_m = {1.2e-5, 0.0021};
    step.outlier = {0, 0};
    step.sensor_speed_mps = {0.42, 0.45};
    const std::string message = odomice::remote::encode_health(
        step, {{"Genius Laser Mouse", "usb-0000:00:14.0-1", 0.7}, {"Logitech B100", "usb-0000:00:14.0-2", 0.7}}, {0, 0});
    QFile doc(QStringLiteral(ODOMICE_DOCS_DIR "/remote-protocol.md"));
    QVERIFY(doc.open(QIODevice::ReadOnly));
    QVERIFY2(doc.readAll().contains(QByteArray::fromStdString("```json\n" + message + "\n```")), message.c_str());

    const auto schema = nlohmann::json::parse(odomice::foxglove::mouse_health_schema());
    const auto parsed = nlohmann::json::parse(message);
    for (const auto& [key, value] : parsed.items()) QVERIFY2(schema["properties"].contains(key), key.c_str());
    for (const auto& key : schema["required"]) QVERIFY(parsed.contains(key.get<std::string>()));
    const auto& item = schema["properties"]["mice"]["items"];
    for (const auto& mouse : parsed["mice"]) {
      for (const auto& [key, value] : mouse.items()) QVERIFY2(item["properties"].contains(key), key.c_str());
      for (const auto& key : item["required"]) QVERIFY(mouse.contains(key.get<std::string>()));
      const auto& states = item["properties"]["status"]["enum"];
      QVERIFY(std::find(states.begin(), states.end(), mouse["status"]) != states.end());
    }
    // The enum names every health state, in the order of their values.
    const auto& states = item["properties"]["status"]["enum"];
    QCOMPARE(states.size(), std::size_t(7));
    for (std::size_t v = 0; v < states.size(); ++v)
      QCOMPARE(states[v].get<std::string>(), std::string(odomice::to_string(odomice::MouseHealth(v))));
  }

  // Every committed seed and crash reproducer of fuzz_remote_message keeps
  // the parser's contract (as text and as binary).
  void fuzz_corpus_and_regressions() {
    int files = 0;
    for (const char* sub : {"corpus/fuzz_remote_message", "regressions/fuzz_remote_message"}) {
      QDir dir(QStringLiteral(ODOMICE_FUZZ_DIR "/") + QString::fromLatin1(sub));
      for (const QFileInfo& fi : dir.entryInfoList(QDir::Files)) {
        QFile f(fi.filePath());
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray data = f.readAll();
        for (MessageType type : {MessageType::text, MessageType::binary}) {
          const std::string broken = odomice::remote::testing::check_client_message_contract(
              std::string_view(data.constData(), static_cast<std::size_t>(data.size())), type);
          QVERIFY2(broken.empty(), qPrintable(fi.fileName() + QStringLiteral(": ") + QString::fromStdString(broken)));
        }
        ++files;
      }
    }
    QVERIFY2(files >= 10, "the seed corpus is committed");
  }
};

QTEST_GUILESS_MAIN(TestRemoteMessages)
#include "tst_remote_messages.moc"
