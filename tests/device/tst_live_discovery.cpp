// SPDX-License-Identifier: MIT
// Device tests of mouse discovery: which umockdev devices are mice, and what
// we learn about each (node, name, phys, port, ids, MOUSE_DPI).
#include <QTest>

#include <cerrno>

#include "fake_testbed.hpp"
#include "odomice/device_discovery.hpp"

using namespace odomice;
using namespace odomice::test;

namespace {

FakeDevice mouse(int n, const char* name, const char* phys, std::uint16_t vendor, std::uint16_t product) {
  FakeDevice d;
  d.event_number = n;
  d.input_number = n + 10;
  d.name = name;
  d.phys = phys;
  d.vendor = vendor;
  d.product = product;
  return d;
}

}  // namespace

class TestLiveDiscovery : public QObject {
  Q_OBJECT
 private slots:
  void lists_mice_with_names_and_ports_and_skips_other_devices() {
    FakeTestbed bed;
    // Added out of order on purpose: the list comes in eventN order.
    FakeDevice m7 = mouse(7, "Genius Laser Mouse", "usb-0000:00:14.0-2/input0", 0x0458, 0x003a);
    FakeDevice m3 = mouse(3, "Logitech USB Optical Mouse", "usb-0000:00:14.0-1.4/input0", 0x046d, 0xc077);
    m3.mouse_dpi = "400@125 *800@125 1600@125";
    FakeDevice m12 = mouse(12, "PixArt USB Optical Mouse", "usb-0000:00:14.0-3/input1", 0x093a, 0x2510);
    FakeDevice kbd = mouse(4, "Dell USB Keyboard", "usb-0000:00:14.0-5/input0", 0x413c, 0x2107);
    kbd.kind = FakeKind::keyboard;
    FakeDevice pad = mouse(5, "SynPS/2 Synaptics TouchPad", "isa0060/serio1/input0", 0x0002, 0x0007);
    pad.kind = FakeKind::touchpad;
    for (const auto* d : {&m7, &m3, &m12, &kbd, &pad}) QVERIFY2(bed.add(*d), bed.error().c_str());

    auto mice = discover_mice();
    QVERIFY2(mice.ok(), mice.ok() ? "" : mice.error().message.c_str());
    QCOMPARE(mice->size(), std::size_t{3});
    const auto& a = (*mice)[0];
    QCOMPARE(a.node, std::string("/dev/input/event3"));
    QCOMPARE(a.name, std::string("Logitech USB Optical Mouse"));
    QCOMPARE(a.phys, std::string("usb-0000:00:14.0-1.4/input0"));
    QCOMPARE(a.port, std::string("usb-0000:00:14.0-1.4"));
    QCOMPARE(a.vendor, std::uint16_t{0x046d});
    QCOMPARE(a.product, std::uint16_t{0xc077});
    QCOMPARE(a.bustype, std::uint16_t{3});
    QCOMPARE(a.mouse_dpi, std::optional<int>(800));  // the '*' entry
    QCOMPARE((*mice)[1].node, std::string("/dev/input/event7"));
    QCOMPARE((*mice)[1].port, std::string("usb-0000:00:14.0-2"));
    QCOMPARE((*mice)[1].mouse_dpi, std::optional<int>());
    QCOMPARE((*mice)[2].node, std::string("/dev/input/event12"));
    QCOMPARE((*mice)[2].port, std::string("usb-0000:00:14.0-3"));
    QCOMPARE((*mice)[2].vendor, std::uint16_t{0x093a});
  }

  void empty_system_is_an_empty_list() {
    FakeTestbed bed;
    auto mice = discover_mice();
    QVERIFY(mice.ok());
    QCOMPARE(mice->size(), std::size_t{0});
  }

  void describes_one_node() {
    FakeTestbed bed;
    FakeDevice m = mouse(9, "Fake", "usb-0000:00:14.0-7/input0", 1, 2);
    QVERIFY2(bed.add(m), bed.error().c_str());
    auto info = describe_input_node("/dev/input/event9");
    QVERIFY(info.ok());
    QCOMPARE(info->port, std::string("usb-0000:00:14.0-7"));
    auto missing = describe_input_node("/dev/input/event99");
    QVERIFY(!missing.ok());
    QCOMPARE(missing.error().code, Errc::not_found);
    QVERIFY(missing.error().message.find("/dev/input/event99") != std::string::npos);
  }

  void mouse_dpi_data() {
    QTest::addColumn<QString>("value");
    QTest::addColumn<int>("dpi");  // 0: does not parse
    QTest::newRow("single") << QStringLiteral("800") << 800;
    QTest::newRow("single with rate") << QStringLiteral("1000@500") << 1000;
    QTest::newRow("starred default") << QStringLiteral("400@125 *800@125 1600@125") << 800;
    QTest::newRow("no star: first") << QStringLiteral("400@125 800@125") << 400;
    QTest::newRow("garbage") << QStringLiteral("fast") << 0;
    QTest::newRow("trailing junk") << QStringLiteral("800dpi") << 0;
    QTest::newRow("empty") << QString() << 0;
  }
  void mouse_dpi() {
    QFETCH(QString, value);
    QFETCH(int, dpi);
    const auto parsed = parse_mouse_dpi(value.toStdString());
    QCOMPARE(parsed.value_or(0), dpi);
  }

  void open_errors_are_one_clear_line_data() {
    QTest::addColumn<int>("err");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("must_contain");
    QTest::newRow("EACCES") << EACCES << int(Errc::permission_denied) << QStringLiteral("'input' group");
    QTest::newRow("EACCES rule") << EACCES << int(Errc::permission_denied)
                                 << QStringLiteral("/usr/lib/udev/rules.d/70-odomice.rules");
    QTest::newRow("EBUSY") << EBUSY << int(Errc::busy) << QStringLiteral("grabbed");
    QTest::newRow("ENODEV") << ENODEV << int(Errc::no_device) << QStringLiteral("unplugged");
    QTest::newRow("ENOENT") << ENOENT << int(Errc::not_found) << QStringLiteral("no such device node");
    QTest::newRow("EIO") << EIO << int(Errc::io_error) << QStringLiteral("Input/output error");
  }
  void open_errors_are_one_clear_line() {
    QFETCH(int, err);
    QFETCH(int, code);
    QFETCH(QString, must_contain);
    const Error e = input_node_error("/dev/input/event5", err, "open");
    QCOMPARE(int(e.code), code);
    QVERIFY2(e.message.find(must_contain.toStdString()) != std::string::npos, e.message.c_str());
    QVERIFY2(e.message.starts_with("/dev/input/event5: "), e.message.c_str());
    QVERIFY(e.message.find('\n') == std::string::npos);
    QVERIFY2(e.message.find("root") == std::string::npos, e.message.c_str());
  }
};

QTEST_GUILESS_MAIN(TestLiveDiscovery)
#include "tst_live_discovery.moc"
