// SPDX-License-Identifier: MIT
// robot-runtime: print the robot's pose 50 times a second with odomice.
//
//   robot-runtime CAL.json              the calibrated mice, live
//   robot-runtime CAL.json REC.yaml     a recording, replayed in real time
//   robot-runtime CAL.json --simulate   the simulator driving the calibrated mice
//
// One CSV row per 20 ms on stdout (flushed: pipe it into the robot's code):
// t_s,x_m,y_m,phi_rad,mice_ok. Ctrl-C stops it; a recording stops at its end.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>

#include <odomice/odometer.hpp>

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int) { g_stop = 1; }

odomice::Result<std::unique_ptr<odomice::Odometer>> open_odometer(const odomice::Calibration& calibration,
                                                                   const std::string& cal_path,
                                                                   const std::string& what) {
  if (what.empty()) return odomice::Odometer::open_live(calibration);
  if (what != "--simulate") return odomice::Odometer::open_recording(calibration, what);
  // The simulator drives the calibration's own mice along the default arcs.
  auto robot = odomice::load_simulated_robot(cal_path);
  if (!robot) return std::move(robot).error();
  return odomice::Odometer::open_simulator(calibration, *robot, odomice::SimulationOptions{});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: robot-runtime CAL.json [REC.yaml | --simulate]\n");
    return 2;
  }
  auto calibration = odomice::load_calibration(argv[1]);
  if (!calibration) {
    std::fprintf(stderr, "robot-runtime: %s\n", calibration.error().message.c_str());
    return 2;
  }
  auto odometer = open_odometer(*calibration, argv[1], argc == 3 ? argv[2] : "");
  if (!odometer) {
    std::fprintf(stderr, "robot-runtime: %s\n", odometer.error().message.c_str());
    return odomice::is_bad_input(odometer.error().code) ? 2 : 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  odomice::Odometer& odo = **odometer;
  if (odomice::Status started = odo.start(); !started) {
    std::fprintf(stderr, "robot-runtime: %s\n", started.error().message.c_str());
    return 1;
  }

  std::printf("t_s,x_m,y_m,phi_rad,mice_ok\n");
  odomice::OdometryUpdate u;
  auto tick = std::chrono::steady_clock::now();
  while (!g_stop && odo.running()) {
    tick += std::chrono::milliseconds(20);  // 50 Hz, like a robot's control loop
    std::this_thread::sleep_until(tick);
    odo.latest(u);
    std::size_t ok = 0;
    for (const odomice::MouseStatus& m : u.mice) ok += m.health == odomice::MouseHealth::ok;
    std::printf("%.3f,%.4f,%.4f,%.4f,%zu/%zu\n", u.t_s, u.pose.x_m, u.pose.y_m, u.pose.phi_rad, ok,
                u.mice.size());
    std::fflush(stdout);
  }
  odo.stop();
  if (odomice::Status end = odo.wait(); !end) {
    std::fprintf(stderr, "robot-runtime: %s\n", end.error().message.c_str());
    return 1;
  }
  return 0;
}
