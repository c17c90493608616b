// odomice simulate: drive the built-in simulated robot through a scenario and
// write what its mice reported as a recording (plus the true path).
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "odomice/pose_csv.hpp"
#include "odomice/recording.hpp"
#include "odomice/simulator.hpp"

namespace odomice::cli {
namespace {

struct SimulateArgs {
  std::string scenario;
  std::string mice_path;
  std::uint64_t seed = 1;
  std::string output;
  std::string truth;
  SimulationOptions options;
  bool ideal = false;
};

int run_simulate(const SimulateArgs& args) {
  auto scenario = parse_scenario(args.scenario);
  if (!scenario) return report(scenario.error());
  SimulatedRobot robot = default_simulated_robot();
  if (!args.mice_path.empty()) {
    auto loaded = load_simulated_robot(args.mice_path);
    if (!loaded) return report(loaded.error());
    robot = std::move(*loaded);
  }
  SimulationOptions options = args.options;
  options.scenario = *scenario;
  options.seed = args.seed;
  options.noise = !args.ideal;

  auto source = make_simulator(robot, options);
  auto writer = RecordingWriter::create(args.output, source->devices());
  if (!writer) return report(writer.error());
  if (Status st = for_each_frame(*source, [&](const Frame& f) { return (*writer)->write(f); }); !st)
    return report(st.error());
  if (auto st = (*writer)->close(); !st) return report(st.error());
  if (!args.truth.empty())
    if (auto st = write_pose_csv(args.truth, source->truth()); !st) return report(st.error());
  return kExitOk;
}

}  // namespace

Runner add_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* sub = app.add_subcommand("simulate", "Write a recording of the simulated robot driving a scenario");
  sub->add_option("--scenario", args->scenario,
                  "forward|lateral|spin|square|umbmark-cw|umbmark-ccw|arcs")->required();
  sub->add_option("--mice", args->mice_path,
                  "Mice in the calibration schema, with optional \"simulation\" keys (default: built-in 4 mice)");
  sub->add_option("--seed", args->seed, "Random seed (same seed, same recording)");
  sub->add_option("-o,--output", args->output, "Recording to write (libinput-record YAML)")->required();
  sub->add_option("--truth", args->truth, "Also write the true path as CSV (t_s,x_m,y_m,phi_rad)");
  sub->add_option("--distance", args->options.distance_m, "forward/lateral push length in metres")
      ->capture_default_str()->check(CLI::Range(0.01, 10.0));
  sub->add_option("--turns", args->options.turns, "spin: signed number of turns (CCW > 0)")
      ->capture_default_str()->check(CLI::Range(-20.0, 20.0));
  sub->add_option("--side", args->options.side_m, "square/umbmark side in metres")
      ->capture_default_str()->check(CLI::Range(0.05, 10.0));
  sub->add_option("--duration", args->options.duration_s, "arcs: seconds of driving (0 = about 2.5 m)")
      ->check(CLI::Range(0.0, 86400.0));
  sub->add_flag("--ideal", args->ideal, "Ideal mice: no count noise (quantisation only)");
  return [args] { return run_simulate(*args); };
}

}  // namespace odomice::cli
