// SPDX-License-Identifier: MIT
// odomice calibrate: maneuver recordings → calibration JSON (docs/design.md#calibration).
// -o is written (atomically) only after everything succeeded; an existing -o
// is read first, to check the spin and to print the per-parameter change.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "odomice/calibration_export.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/calibration_solver.hpp"
#include "odomice/recording.hpp"

namespace odomice::cli {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The forward push's devices define the mice; every other recording must
// hold the same devices (matched by port, node, then order).
Result<Maneuver> read_maneuver(const std::string& path, const Calibration& skeleton, ManeuverKind kind,
                               double value) {
  auto source = open_recording(path);
  if (!source) return source.error();
  const auto devices = (*source)->devices();
  // Mice only: a keyboard recorded beside them declares no REL_X/REL_Y.
  const auto mice = static_cast<std::size_t>(std::count_if(
      devices.begin(), devices.end(), [](const DeviceInfo& d) { return d.reports_rel_xy.value_or(true); }));
  if (mice != skeleton.mice.size())
    return Error{Errc::device_mismatch, path + ": holds " + std::to_string(mice) + " mice, the forward push " +
                                            std::to_string(skeleton.mice.size())};
  auto map = match_devices(skeleton, devices);
  if (!map) return Error{map.error().code, path + ": " + map.error().message + " of the forward push"};
  auto m = record_maneuver(**source, *map, skeleton.mice.size(), kind, value, path);
  if (!m) return m.error();
  if (m->total.empty() || m->duration_s <= 0.0)
    return Error{Errc::invalid_argument, path + ": no motion recorded for the " + std::string(to_string(kind))};
  return m;
}

void print_result(const CalibrationResult& r, const std::optional<Calibration>& previous) {
  std::printf("method %s%s, %d iteration(s)\n", to_string(r.method),
              r.axes_tied ? " (c_x = c_y)" : "", r.iterations);
  for (std::size_t i = 0; i < r.calibration.mice.size(); ++i) {
    const MouseModel& m = r.calibration.mice[i];
    const MouseSigma& s = r.sigma[i];
    std::printf("mouse %zu %s: theta %.4f ± %.4f deg, position (%.2f ± %.2f, %.2f ± %.2f) mm, "
                "counts/m (%.0f ± %.0f, %.0f ± %.0f)\n",
                i + 1, m.device.port.c_str(), m.theta_rad / kDeg, s.theta_rad / kDeg, m.position_m.x * 1e3,
                s.position_m.x * 1e3, m.position_m.y * 1e3, s.position_m.y * 1e3, m.counts_per_m.x,
                s.counts_per_m.x, m.counts_per_m.y, s.counts_per_m.y);
  }
  for (const ManeuverResidual& res : r.residuals) {
    if (!res.used)  // the warning above says why (a mouse lifted off or went too fast)
      std::printf("residual %s %s: not used\n", to_string(res.kind), res.origin.c_str());
    else
      std::printf("residual %s %s: %.3f mm RMS\n", to_string(res.kind), res.origin.c_str(), res.rms_m * 1e3);
  }
  if (!previous) return;
  for (const MouseDifference& d : compare_calibrations(r.calibration, *previous)) {
    if (d.previous < 0) {
      std::printf("change mouse %zu: new (not in the previous calibration)\n", d.mouse + 1);
      continue;
    }
    std::printf("change mouse %zu: theta %+.4f deg, position (%+.2f, %+.2f) mm, counts/m (%+.3f %%, %+.3f %%)\n",
                d.mouse + 1, d.theta_rad / kDeg, d.position_m.x * 1e3, d.position_m.y * 1e3,
                d.counts_per_m_rel.x * 100, d.counts_per_m_rel.y * 100);
  }
}

}  // namespace

int run_calibrate(const CalibrateArgs& args) {
  auto method = parse_calibration_method(args.method);
  if (!method) return report(method.error());
  if (!args.lateral.empty() && !args.lateral_distance_m)
    return usage_error("calibrate: --lateral needs --lateral-distance (metres, > 0 to the left)");
  if (args.lateral.empty() && args.lateral_distance_m)
    return usage_error("calibrate: --lateral-distance needs --lateral REC");
  if (!(std::isfinite(args.distance_m) && args.distance_m != 0.0))
    return usage_error("calibrate: --distance must be a non-zero length in metres");
  if (!(std::isfinite(args.turns) && args.turns != 0.0))
    return usage_error("calibrate: --turns must be a non-zero number of turns (CCW > 0)");
  if (args.lateral_distance_m && !(std::isfinite(*args.lateral_distance_m) && *args.lateral_distance_m != 0.0))
    return usage_error("calibrate: --lateral-distance must be a non-zero length in metres");

  // The mice are the forward push's devices.
  auto forward_source = open_recording(args.forward);
  if (!forward_source) return report(forward_source.error());
  CalibrationInput input;
  input.surface = args.surface;
  Calibration skeleton;
  for (const DeviceInfo& d : (*forward_source)->devices()) {
    if (!d.reports_rel_xy.value_or(true)) continue;  // a keyboard recorded beside the mice
    input.mice.push_back(DeviceRef{d.port, d.name, d.node});
    input.mouse_dpi.push_back(d.mouse_dpi);
    MouseModel m;
    m.device = input.mice.back();
    skeleton.mice.push_back(m);
  }
  if (skeleton.mice.empty()) return report(Error{Errc::invalid_argument, args.forward + ": holds no mice"});

  struct Job {
    const std::string* path;
    ManeuverKind kind;
    double value;
  };
  std::vector<Job> jobs{{&args.forward, ManeuverKind::forward, args.distance_m},
                        {&args.spin, ManeuverKind::spin, args.turns}};
  if (!args.lateral.empty()) jobs.push_back({&args.lateral, ManeuverKind::lateral, *args.lateral_distance_m});
  for (const std::string& d : args.drives) jobs.push_back({&d, ManeuverKind::drive, 0.0});
  for (const Job& job : jobs) {
    auto m = read_maneuver(*job.path, skeleton, job.kind, job.value);
    if (!m) return report(m.error());
    input.maneuvers.push_back(std::move(*m));
  }

  // A previous calibration at -o: compared and used to check the spin.
  std::optional<Calibration> previous;
  if (std::FILE* f = std::fopen(args.output.c_str(), "rb")) {
    std::fclose(f);
    auto prev = load_calibration(args.output);
    if (prev) previous = *prev;
    else std::fprintf(stderr, "odomice: note: %s is not compared: %s\n", args.output.c_str(),
                      prev.error().message.c_str());
  }
  input.reference = previous;

  auto result = solve_calibration(input, *method);
  if (!result) return report(result.error());
  const Calibration to_save = calibration_with_metadata(*result, input, iso8601_utc_now());
  if (auto s = save_calibration(to_save, args.output); !s) return report(s.error());
  print_result(*result, previous);
  return kExitOk;
}

}  // namespace odomice::cli
