// SPDX-License-Identifier: MIT
// odomice simulate: drive the built-in simulated robot through a scenario and
// write what its mice reported as a recording (plus the true path and the
// faults it simulated, with a one-line summary of them on stderr).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "fault_report.hpp"
#include "odomice/pose_csv.hpp"
#include "odomice/recording.hpp"
#include "odomice/simulator.hpp"

namespace odomice::cli {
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
  const std::vector<FaultInterval> faults = simulated_faults(robot, options);
  if (!args.faults.empty())
    if (auto st = write_faults_csv(args.faults, faults); !st) return report(st.error());
  if (const std::string summary = fault_summary(faults, robot.mice.size()); !summary.empty())
    std::fprintf(stderr, "odomice: simulated faults: %s\n", summary.c_str());
  return kExitOk;
}

}  // namespace odomice::cli
