// SPDX-License-Identifier: MIT
// The Odometer factories: which devices to open, and the checks that make a
// bad calibration or a mismatched source fail at open, not while running.
#include <cmath>
#include <set>

#include "odometer_impl.hpp"
#include "odomice/device_discovery.hpp"
#include "odomice/log.hpp"
#include "odomice/recording.hpp"

namespace odomice {
namespace {

// Live mice to open: the calibration's ports when it names any, so the
// robot's other pointing devices (a maintenance mouse, a touchpad) are left
// alone instead of failing the device match.
Result<std::vector<std::string>> calibrated_nodes(const Calibration& calibration) {
  std::set<std::string> ports;
  for (const MouseModel& m : calibration.mice)
    if (!m.device.port.empty()) ports.insert(m.device.port);
  if (ports.empty()) return std::vector<std::string>{};  // LiveSource opens every mouse
  auto mice = discover_mice();
  if (!mice) return std::move(mice).error();
  std::vector<std::string> nodes;
  std::set<std::string> found;
  for (const DeviceInfo& d : *mice) {
    if (ports.count(d.port) != 0 && found.insert(d.port).second) nodes.push_back(d.node);
  }
  std::string missing;
  for (const std::string& p : ports)
    if (found.count(p) == 0) missing += (missing.empty() ? "" : ", ") + p;
  if (nodes.empty())
    return Error{Errc::not_found, "live mice: none of the calibrated ports is plugged in (" + missing + ")"};
  if (!missing.empty()) log_warning("live mice: calibrated mice not plugged in: " + missing);
  return nodes;
}

}  // namespace

Result<std::unique_ptr<Odometer>> Odometer::open_source(Calibration calibration,
                                                        std::unique_ptr<Source> source,
                                                        OdometerOptions options, bool live) {
  if (!source) return Error{Errc::invalid_argument, "odometer: no source"};
  if (calibration.mice.empty()) return Error{Errc::invalid_argument, "odometer: the calibration has no mice"};
  const double period_s = options.estimator.period_s;
  if (!std::isfinite(period_s) || period_s < kMinPeriodS || period_s > kMaxPeriodS)
    return Error{Errc::invalid_argument, "odometer: estimator period_s " + std::to_string(period_s) +
                                             " is outside 0.001-0.1 s"};
  auto map = match_devices(calibration, source->devices());
  if (!map) return Error{map.error().code, source->description() + ": " + map.error().message};
  auto impl = std::make_unique<Impl>(std::move(calibration), std::move(source), std::move(*map),
                                     std::move(options), live);
  return std::unique_ptr<Odometer>(new Odometer(std::move(impl)));
}

Result<std::unique_ptr<Odometer>> Odometer::open_live(Calibration calibration, OdometerOptions options) {
  std::vector<std::string> nodes = options.live_nodes;
  if (nodes.empty()) {
    auto found = calibrated_nodes(calibration);
    if (!found) return std::move(found).error();
    nodes = std::move(*found);
  }
  auto live = LiveSource::open(nodes, options.live);
  if (!live) return std::move(live).error();
  return open_source(std::move(calibration), std::unique_ptr<Source>(std::move(*live)), std::move(options),
                     /*live=*/true);
}

Result<std::unique_ptr<Odometer>> Odometer::open_recording(Calibration calibration, const std::string& path,
                                                           OdometerOptions options) {
  auto source = ::odomice::open_recording(path);
  if (!source) return std::move(source).error();
  return open_source(std::move(calibration), std::move(*source), std::move(options), /*live=*/false);
}

Result<std::unique_ptr<Odometer>> Odometer::open_simulator(Calibration calibration, const SimulatedRobot& robot,
                                                           const SimulationOptions& simulation,
                                                           OdometerOptions options) {
  return open_source(std::move(calibration), make_simulator(robot, simulation), std::move(options),
                     /*live=*/false);
}

}  // namespace odomice
