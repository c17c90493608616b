// SPDX-License-Identifier: MIT
// The robot runtime (odomice/odometer.hpp) on live mice: umockdev fake mice
// (runs under umockdev-wrapper), reports written in real time. Checks what
// only the live path does: opening just the calibrated ports, the pose of a
// known push, steps going on while the mice are still, and an unplugged
// mouse showing `removed` while the others go on.
#include <QTest>

#include <chrono>
#include <cmath>
#include <thread>

#include "fake_testbed.hpp"
#include "odomice/odometer.hpp"

using namespace odomice;
using namespace odomice::test;

namespace {

constexpr double kCountsPerM = 40000.0;

// Three mice noses forward (θ = 0) around the origin, on ports 1..3.
Calibration calibration() {
  Calibration c;
  const Vec2 positions[] = {{0.1, 0.1}, {-0.1, 0.1}, {0.0, -0.1}};
  for (int i = 0; i < 3; ++i) {
    MouseModel m;
    m.device.port = "usb-0000:00:14.0-" + std::to_string(i + 1);
    m.position_m = positions[i];
    m.counts_per_m = {kCountsPerM, kCountsPerM};
    c.mice.push_back(m);
  }
  return c;
}

}  // namespace

class TestLiveOdometer : public QObject {
  Q_OBJECT
 private slots:
  void live_push_unplug_and_still_steps() {
    FakeTestbed bed;
    const std::vector<FakeDevice> mice{mouse_on_port(10, 1), mouse_on_port(11, 2), mouse_on_port(12, 3)};
    for (const auto& m : mice) QVERIFY2(bed.add(m), bed.error().c_str());
    const FakeDevice stranger = mouse_on_port(13, 9);  // e.g. a maintenance mouse: not calibrated
    QVERIFY2(bed.add(stranger), bed.error().c_str());

    auto odometer = Odometer::open_live(calibration());
    QVERIFY2(odometer, odometer ? "" : odometer.error().message.c_str());
    Odometer& odo = **odometer;
    // Only the calibrated ports were opened (the stranger would otherwise be
    // a device_mismatch).
    QCOMPARE(odo.devices().size(), std::size_t{3});
    for (const DeviceInfo& d : odo.devices()) QVERIFY2(d.port != stranger.usb_port(), d.port.c_str());
    QVERIFY(odo.start());

    // A 5 cm push: 100 reports of REL_Y = -20 per mouse (nose forward:
    // forward motion is negative REL_Y), one round per 8 ms as a 125 Hz
    // mouse, stamped now. Every mouse sees the same motion, so the fit is
    // exact: x = 100 · 20 / 40000 m, up to rounding (1e-9 m).
    constexpr int kReports = 100;
    for (int k = 0; k < kReports; ++k) {
      const std::int64_t t = monotonic_now_us();
      for (int i = 0; i < 3; ++i) QVERIFY(bed.write_motion(mice[i], t + i, 0, -20));
      std::this_thread::sleep_for(std::chrono::milliseconds(8));
    }
    const double expected_x = kReports * 20 / kCountsPerM;
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(odo.latest().pose.x_m - expected_x) < 1e-9, 5000);
    OdometryUpdate u = odo.latest();
    // y: the mice's reports are 1-2 µs apart, so a step boundary splits a
    // report's 20 counts a little differently per mouse (0.005 counts,
    // 1.3e-7 m): a transient turn of ~1e-6 rad that the next step undoes
    // (φ ends at 0) but that leaves y off by ~1e-7 m; 1e-6 m bounds it.
    QVERIFY2(std::abs(u.pose.y_m) < 1e-6 && std::abs(u.pose.phi_rad) < 1e-9,
             qPrintable(QStringLiteral("%1 %2").arg(u.pose.y_m).arg(u.pose.phi_rad)));
    for (const MouseStatus& m : u.mice) {
      QCOMPARE(m.frames, std::uint64_t{kReports});
      QVERIFY(m.health != MouseHealth::removed && m.health != MouseHealth::dropped);
    }

    // Still mice send nothing, yet steps go on (advance on the read timeout):
    // 300 ms are 30 steps of 10 ms; at least 5 on a loaded machine.
    const std::uint64_t steps = u.steps;
    QTRY_VERIFY_WITH_TIMEOUT(odo.latest().steps >= steps + 5, 3000);
    QVERIFY(std::abs(odo.latest().pose.x_m - expected_x) < 1e-9);

    // Unplug mouse 2: it shows removed, the odometer runs on.
    bed.remove(mice[1]);
    QTRY_VERIFY_WITH_TIMEOUT(odo.latest().mice[1].health == MouseHealth::removed, 5000);
    QVERIFY(odo.running());
    odo.stop();
    QVERIFY(odo.wait());
  }

  void no_calibrated_port_plugged_in() {
    FakeTestbed bed;
    QVERIFY2(bed.add(mouse_on_port(13, 9)), bed.error().c_str());
    auto odometer = Odometer::open_live(calibration());
    QVERIFY(!odometer);
    QCOMPARE(odometer.error().code, Errc::not_found);
    QVERIFY2(odometer.error().message.find("usb-0000:00:14.0-1") != std::string::npos,
             odometer.error().message.c_str());
  }
};

QTEST_GUILESS_MAIN(TestLiveOdometer)
#include "tst_live_odometer.moc"
