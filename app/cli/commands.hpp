// SPDX-License-Identifier: MIT
// The odomice subcommands (docs/design.md#command-line): what each one's options parse
// into, and the function that runs it. command_line.cpp fills these structs
// from argv (the only file that uses CLI11: its inline code costs 9 s at -O2
// and 16 s under ASan in every file that declares options, so one file does
// it for all); the cmd_*.cpp files run them and never see the parser.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "odomice/estimator.hpp"  // kDefaultPeriodS
#include "odomice/simulator.hpp"  // SimulationOptions

namespace odomice::cli {

struct SimulateArgs {
  std::string scenario;
  std::string mice_path;
  std::uint64_t seed = 1;
  std::string output;
  std::string truth;
  std::string faults;  // --faults: simulated_faults() as CSV
  SimulationOptions options;
  bool ideal = false;
};
int run_simulate(const SimulateArgs& args);

struct InfoArgs {
  std::string recording;
  bool json = false;
};
int run_info(const InfoArgs& args);

struct TrackArgs {
  std::string params;
  double period_ms = kDefaultPeriodS * 1e3;
  std::string method = "twist";
  bool no_outliers = false;
  double max_sensor_speed_mps = 0.0;  // > 0: every mouse's tracking limit (else the calibration's)
  std::string recording;
  std::string output;
};
int run_track(const TrackArgs& args);

struct CalibrateArgs {
  std::string forward;
  double distance_m = 0.0;
  std::string spin;
  double turns = 0.0;
  std::string lateral;
  std::optional<double> lateral_distance_m;
  std::vector<std::string> drives;
  std::string method = "joint";
  std::string surface = "unnamed surface";
  std::string output;
};
int run_calibrate(const CalibrateArgs& args);

struct ExportArgs {
  std::string format;
  std::string input;
  std::string output;
};
int run_export(const ExportArgs& args);

struct DevicesArgs {
  bool json = false;
};
int run_devices(const DevicesArgs& args);

struct RecordArgs {
  std::string output;
  double duration_s = 0.0;  // 0: until SIGINT / SIGTERM
  bool grab = false;
  std::vector<std::string> nodes;
};
int run_record(const RecordArgs& args);

struct UdevRuleArgs {
  std::string calibration;
  std::string output;
};
int run_udev_rule(const UdevRuleArgs& args);

struct ServeArgs {
  std::string params;
  std::string listen = "127.0.0.1:8765";
  double period_ms = kDefaultPeriodS * 1e3;
  std::string method = "twist";
  bool no_outliers = false;
  double speed = 1.0;
  bool exit_at_end = false;
  std::size_t wait_subscribers = 0;
  std::string recording;
};
int run_serve(const ServeArgs& args);

// argv → the chosen subcommand's struct → its run_*(); the exit code
// (0 ok, 1 runtime error, 2 bad input).
int run_command_line(int argc, char** argv);

}  // namespace odomice::cli
