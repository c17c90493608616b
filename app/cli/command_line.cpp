// SPDX-License-Identifier: MIT
// The command line of odomice (docs/design.md#command-line): every subcommand's options,
// parsed into the structs of commands.hpp, then the chosen one is run.
//
// This is the only file that uses CLI11. CLI11 2.1 is header-only, and the
// inline code a file instantiates by declaring options (App, Option, the
// validators, lexical_cast) cost 9 s at -O2 and 16 s under ASan per file;
// with the options spread over ten files that was half the sanitizer
// build. Declared here once, it is compiled once.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_support.hpp"
#include "commands.hpp"

namespace odomice::cli {
namespace {

CLI::App* add_simulate(CLI::App& app, SimulateArgs& args) {
  auto* sub = app.add_subcommand("simulate", "Write a recording of the simulated robot driving a scenario");
  sub->add_option("--scenario", args.scenario,
                  "forward|lateral|spin|square|umbmark-cw|umbmark-ccw|arcs|fast|bumpy")->required();
  sub->add_option("--mice", args.mice_path,
                  "Mice in the calibration schema, with optional \"simulation\" keys (default: built-in 4 mice)");
  sub->add_option("--seed", args.seed, "Random seed (same seed, same recording)");
  sub->add_option("-o,--output", args.output, "Recording to write (libinput-record YAML)")->required();
  sub->add_option("--truth", args.truth, "Also write the true path as CSV (t_s,x_m,y_m,phi_rad)");
  sub->add_option("--faults", args.faults,
                  "Also write the simulated faults as CSV (mouse,kind,begin_s,end_s; mouse from 1)");
  sub->add_option("--distance", args.options.distance_m, "forward/lateral push length in metres")
      ->capture_default_str()->check(CLI::Range(0.01, 10.0));
  sub->add_option("--turns", args.options.turns, "spin: signed number of turns (CCW > 0)")
      ->capture_default_str()->check(CLI::Range(-20.0, 20.0));
  sub->add_option("--side", args.options.side_m, "square/umbmark side in metres")
      ->capture_default_str()->check(CLI::Range(0.05, 10.0));
  sub->add_option("--duration", args.options.duration_s,
                  "arcs, fast, bumpy: seconds of driving (0 = arcs about 2.5 m, fast 20 s, bumpy 30 s)")
      ->check(CLI::Range(0.0, 86400.0));
  sub->add_flag("--ideal", args.ideal, "Ideal mice: no count noise (quantisation only)");
  return sub;
}

CLI::App* add_info(CLI::App& app, InfoArgs& args) {
  auto* sub = app.add_subcommand("info", "Per-device statistics of a recording");
  sub->add_option("recording", args.recording, "libinput-record YAML, .evemu, or .events (+ .desc)")
      ->required();
  sub->add_flag("--json", args.json, "Print JSON");
  return sub;
}

CLI::App* add_track(CLI::App& app, TrackArgs& args) {
  auto* sub = app.add_subcommand("track", "Estimate the robot's path from a recording");
  sub->add_option("--params", args.params, "Calibration JSON")->required();
  sub->add_option("--period-ms", args.period_ms, "Step length in milliseconds (1-100)")
      ->capture_default_str()->check(CLI::Range(1.0, 100.0));
  sub->add_option("--method", args.method, "twist (default) or paper (Lu-Milios + Eq. 1)")
      ->capture_default_str()->check(CLI::IsMember({"twist", "paper"}));
  sub->add_flag("--no-outliers", args.no_outliers, "Disable leave-one-out outlier rejection");
  sub->add_option("--max-sensor-speed", args.max_sensor_speed_mps,
                  "Every mouse's tracking speed limit in m/s, instead of the calibration's max_speed_mps "
                  "(default 0.7); a sensor moved faster is left out as saturated")
      ->check(CLI::Range(0.05, 20.0));
  sub->add_option("recording", args.recording, "Recording to track (omit for live mice)");
  sub->add_option("-o,--output", args.output, "Pose CSV to write (default: stdout); a .mcap name writes the run as MCAP");
  return sub;
}

CLI::App* add_calibrate(CLI::App& app, CalibrateArgs& args) {
  auto* sub = app.add_subcommand("calibrate", "Calibrate the mice from recorded maneuvers");
  sub->add_option("--forward", args.forward, "Recording of a straight forward push")->required();
  sub->add_option("--distance", args.distance_m, "Measured length of the forward push, metres")->required();
  sub->add_option("--spin", args.spin, "Recording of N full turns about the robot origin")->required();
  sub->add_option("--turns", args.turns, "Signed number of turns (CCW > 0)")->required();
  sub->add_option("--lateral", args.lateral, "Recording of a sideways push (optional)");
  sub->add_option("--lateral-distance", args.lateral_distance_m,
                  "Measured length of the sideways push, metres (> 0 to the left)");
  sub->add_option("--drive", args.drives, "Recording of free driving (repeatable)");
  sub->add_option("--method", args.method, "joint (default: least squares) or paper (Eq. 6-9)")
      ->capture_default_str()
      ->check(CLI::IsMember({"joint", "paper"}));
  sub->add_option("--surface", args.surface, "Name of the surface calibrated on")->capture_default_str();
  sub->add_option("-o,--output", args.output, "Calibration JSON to write")->required();
  return sub;
}

CLI::App* add_export(CLI::App& app, ExportArgs& args) {
  auto* sub = app.add_subcommand("export", "Export a calibration as a C header, JSON or YAML");
  sub->add_option("--format", args.format, "c-header, json or yaml")
      ->required()
      ->check(CLI::IsMember({"c-header", "json", "yaml"}));
  sub->add_option("calibration", args.input, "Calibration JSON")->required();
  sub->add_option("-o,--output", args.output, "File to write ('-': stdout)")->required();
  return sub;
}

CLI::App* add_devices(CLI::App& app, DevicesArgs& args) {
  auto* sub = app.add_subcommand("devices", "List the mice (evdev devices with REL_X and REL_Y)");
  sub->add_flag("--json", args.json, "Print JSON");
  return sub;
}

CLI::App* add_record(CLI::App& app, RecordArgs& args) {
  auto* sub = app.add_subcommand("record", "Record live mice to a libinput-record YAML file");
  sub->add_option("-o,--output", args.output, "Recording to write (REC.yaml)")->required();
  sub->add_option("--duration", args.duration_s, "Stop after S seconds (default: at Ctrl-C)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--grab", args.grab, "Grab the mice (EVIOCGRAB): they stop moving the desktop cursor");
  sub->add_option("nodes", args.nodes, "Event nodes to record (default: every mouse)");
  return sub;
}

CLI::App* add_udev_rule(CLI::App& app, UdevRuleArgs& args) {
  auto* sub = app.add_subcommand("udev-rule", "Print a udev rule hiding the calibrated mice from the desktop");
  sub->add_option("calibration", args.calibration, "Calibration JSON")->required();
  sub->add_option("-o,--output", args.output,
                  "File to write (default: stdout), e.g. /etc/udev/rules.d/71-odomice-hide.rules");
  return sub;
}

CLI::App* add_serve(CLI::App& app, ServeArgs& args) {
  auto* sub = app.add_subcommand(
      "serve", "Serve the pose, mouse health and raw frames over the Foxglove WebSocket protocol");
  sub->add_option("--params", args.params, "Calibration JSON")->required();
  sub->add_option("--listen", args.listen, "ADDR:PORT to listen on (port 0: any free port)")
      ->capture_default_str();
  sub->add_option("--period-ms", args.period_ms, "Step length in milliseconds (1-100)")
      ->capture_default_str()->check(CLI::Range(1.0, 100.0));
  sub->add_option("--method", args.method, "twist (default) or paper (Lu-Milios + Eq. 1)")
      ->capture_default_str()->check(CLI::IsMember({"twist", "paper"}));
  sub->add_flag("--no-outliers", args.no_outliers, "Disable leave-one-out outlier rejection");
  sub->add_option("--speed", args.speed, "Replay speed (1 = real time, 0 = as fast as possible)")
      ->capture_default_str()->check(CLI::Range(0.0, 1000.0));
  sub->add_flag("--exit-at-end", args.exit_at_end, "Exit when the recording ends (default: keep serving)");
  sub->add_option("--wait-for-subscribers", args.wait_subscribers,
                  "Start the replay once this many clients have subscribed")
      ->capture_default_str();
  sub->add_option("recording", args.recording, "Recording to replay (omit for the live mice)");
  return sub;
}

}  // namespace

int run_command_line(int argc, char** argv) {
  CLI::App app{"odomice: dead-reckoning odometry from several optical mice"};
  // At most one subcommand; none prints the help (below) instead of an error,
  // so `odomice` alone shows what it can do.
  app.require_subcommand(0, 1);
  // "odomice X.Y.Z", the project version of CMakeLists.txt (the .deb's too).
  app.set_version_flag("--version", std::string("odomice ") + ODOMICE_VERSION, "Print the version and exit");

  SimulateArgs simulate;
  InfoArgs info;
  TrackArgs track;
  CalibrateArgs calibrate;
  ExportArgs export_args;
  DevicesArgs devices;
  RecordArgs record;
  UdevRuleArgs udev_rule;
  ServeArgs serve;
  struct Subcommand {
    CLI::App* options;
    std::function<int()> run;
  };
  // In the order `odomice --help` lists them.
  const std::vector<Subcommand> subcommands{
      {add_simulate(app, simulate), [&] { return run_simulate(simulate); }},
      {add_info(app, info), [&] { return run_info(info); }},
      {add_track(app, track), [&] { return run_track(track); }},
      {add_calibrate(app, calibrate), [&] { return run_calibrate(calibrate); }},
      {add_export(app, export_args), [&] { return run_export(export_args); }},
      {add_devices(app, devices), [&] { return run_devices(devices); }},
      {add_record(app, record), [&] { return run_record(record); }},
      {add_udev_rule(app, udev_rule), [&] { return run_udev_rule(udev_rule); }},
      {add_serve(app, serve), [&] { return run_serve(serve); }},
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return usage_error(e.what() + std::string(" (see odomice --help)"));
  }
  for (const auto& s : subcommands)
    if (s.options->parsed()) return s.run();
  std::fputs(app.help().c_str(), stdout);
  return 0;
}

}  // namespace odomice::cli
