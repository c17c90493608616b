// odomice track: the robot's path from a recording (or, later, live mice).
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "live_cli.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/estimator.hpp"
#include "odomice/pose_csv.hpp"
#include "odomice/recording.hpp"
#include "odomice/run_mcap.hpp"

namespace odomice::cli {
namespace {

// `-o RUN.mcap` writes the run as MCAP (poses, tf, mouse tracks, health, raw
// frames); any other name is the pose CSV.
bool wants_mcap(const std::string& output) {
  return output.size() > 5 && output.compare(output.size() - 5, 5, ".mcap") == 0;
}

}  // namespace

int run_track(const TrackArgs& args) {
  auto calibration = load_calibration(args.params);
  if (!calibration) return report(calibration.error());
  if (args.recording.empty()) {
    if (wants_mcap(args.output))
      return report(Error{Errc::unsupported, args.output +
                                                 ": MCAP export of live tracking is not supported; "
                                                 "record the mice, then track the recording"});
    EstimatorOptions live_options;
    live_options.period_s = args.period_ms * 1e-3;
    live_options.method = args.method == "paper" ? Method::paper : Method::twist;
    live_options.reject_outliers = !args.no_outliers;
    return run_track_live(*calibration, args.params, live_options, args.output);
  }
  auto source = open_recording(args.recording);
  if (!source) return report(source.error());
  auto device_to_mouse = match_devices(*calibration, (*source)->devices());
  if (!device_to_mouse)
    return report(Error{device_to_mouse.error().code,
                        args.recording + ": " + device_to_mouse.error().message + " in " + args.params});

  EstimatorOptions options;
  options.period_s = args.period_ms * 1e-3;
  options.method = args.method == "paper" ? Method::paper : Method::twist;
  options.reject_outliers = !args.no_outliers;
  Estimator estimator(calibration->mice, *device_to_mouse, options);

  if (wants_mcap(args.output)) {
    auto exporter = RunMcapExporter::create(args.output, (*source)->devices(), calibration->mice,
                                            *device_to_mouse);
    if (!exporter) return report(exporter.error());
    const StepCallback on_step = [&exporter](const Step& step) { exporter->add_step(step); };
    if (Status st = for_each_frame(**source, [&](const Frame& f) {
          exporter->add_frame(f);
          estimator.push(f, on_step);
        });
        !st)
      return report(st.error());
    estimator.finish(on_step);
    if (Status st = exporter->finish(); !st) return report(st.error());
    return kExitOk;
  }

  OutputFile out(args.output);
  if (!out.ok()) return report(Error{Errc::io_error, args.output + ": cannot open for writing"});
  PoseCsvWriter csv(out.get(), calibration->mice.size());
  csv.write_header();
  const StepCallback on_step = [&csv](const Step& step) { csv.write(step); };

  if (Status st = for_each_frame(**source, [&](const Frame& f) { estimator.push(f, on_step); }); !st)
    return report(st.error());
  estimator.finish(on_step);
  if (!out.close())
    return report(Error{Errc::io_error, (args.output.empty() ? std::string("stdout") : args.output) +
                                            ": write failed"});
  return kExitOk;
}

}  // namespace odomice::cli
