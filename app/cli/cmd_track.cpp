// SPDX-License-Identifier: MIT
// odomice track: the robot's path from a recording, or from the live mice
// (live_cli.cpp). A Tracker with one sink: the pose CSV or the MCAP run.
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "live_cli.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/recording.hpp"
#include "odomice/run_mcap.hpp"
#include "odomice/speed_limit.hpp"
#include "odomice/tracking_run.hpp"
#include "track_sinks.hpp"

namespace odomice::cli {
namespace {

// `-o RUN.mcap` writes the run as MCAP (poses, tf, mouse tracks, health, raw
// frames); any other name is the pose CSV.
bool wants_mcap(const std::string& output) {
  return output.size() > 5 && output.compare(output.size() - 5, 5, ".mcap") == 0;
}

// The whole recording, as fast as possible.
Status track_to_end(Source& source, Tracker& tracker) {
  TrackingRun run(source, tracker);
  return run.run([](std::chrono::microseconds) { return true; });
}

}  // namespace

int run_track(const TrackArgs& args) {
  auto calibration = load_calibration(args.params);
  if (!calibration) return report(calibration.error());
  auto options = estimator_options(args.period_ms, args.method, args.no_outliers);
  if (!options) return report(options.error());
  options->max_sensor_speed_mps = args.max_sensor_speed_mps;
  if (args.recording.empty()) {
    if (wants_mcap(args.output))
      return report(Error{Errc::unsupported, args.output +
                                                 ": MCAP export of live tracking is not supported; "
                                                 "record the mice, then track the recording"});
    return run_track_live(*calibration, args.params, *options, args.output);
  }
  auto source = open_recording(args.recording);
  if (!source) return report(source.error());
  TrackerOptions tracker_options;
  tracker_options.estimator = *options;
  auto tracker = Tracker::create(*calibration, (*source)->devices(), tracker_options);
  if (!tracker)
    return report(Error{tracker.error().code,
                        args.recording + ": " + tracker.error().message + " in " + args.params});

  if (wants_mcap(args.output)) {
    // The health messages name the limit each mouse is held to.
    auto exporter = RunMcapExporter::create(args.output, (*source)->devices(),
                                            with_speed_limits(calibration->mice, *options),
                                            tracker->device_to_mouse());
    if (!exporter) return report(exporter.error());
    tracker->add_sink(*exporter);
    if (Status st = track_to_end(**source, *tracker); !st) return report(st.error());
    if (Status st = exporter->finish(); !st) return report(st.error());
    return kExitOk;
  }

  OutputFile out(args.output);
  if (!out.ok()) return report(Error{Errc::io_error, args.output + ": cannot open for writing"});
  PoseCsvSink csv(out.get(), calibration->mice.size(), false);
  tracker->add_sink(csv);
  CoastWarning coast_warning;
  tracker->add_sink(coast_warning);
  if (Status st = track_to_end(**source, *tracker); !st) return report(st.error());
  if (!out.close())
    return report(Error{Errc::io_error, (args.output.empty() ? std::string("stdout") : args.output) +
                                            ": write failed"});
  return kExitOk;
}

}  // namespace odomice::cli
