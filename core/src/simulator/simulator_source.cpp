// The simulator as a Source: merges the mice's report streams in time order.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "mouse_stream.hpp"
#include "odomice/simulator.hpp"
#include "simulated_device.hpp"
#include "trajectory.hpp"

namespace odomice {
namespace {

constexpr std::array<std::pair<Scenario, const char*>, 7> kScenarioNames{{
    {Scenario::forward, "forward"},
    {Scenario::lateral, "lateral"},
    {Scenario::spin, "spin"},
    {Scenario::square, "square"},
    {Scenario::umbmark_cw, "umbmark-cw"},
    {Scenario::umbmark_ccw, "umbmark-ccw"},
    {Scenario::arcs, "arcs"},
}};

// Robots built in code skip the file's checks: the same limits here.
std::optional<Error> check_robot(const SimulatedRobot& robot) {
  auto bad = [](std::string what) {
    return Error{Errc::invalid_argument, "simulator: " + std::move(what)};
  };
  if (robot.mice.empty()) return bad("the robot has no mice");
  if (robot.mice.size() > 256) return bad("more than 256 mice");
  if (!std::isfinite(robot.surface_scale) || !(robot.surface_scale > 0.0))
    return bad("surface_scale must be finite and > 0");
  for (std::size_t i = 0; i < robot.mice.size(); ++i) {
    const SimulatedMouse& m = robot.mice[i];
    const std::string me = "mouse " + std::to_string(i) + ": ";
    const MouseModel& t = m.truth;
    if (!std::isfinite(t.theta_rad) || !std::isfinite(t.position_m.x) || !std::isfinite(t.position_m.y))
      return bad(me + "theta_rad and position_m must be finite");
    if (!std::isfinite(t.counts_per_m.x) || !std::isfinite(t.counts_per_m.y) ||
        !(t.counts_per_m.x > 0.0) || !(t.counts_per_m.y > 0.0))
      return bad(me + "counts_per_m must be finite and > 0");
    if (!(m.poll_hz >= 1.0 && m.poll_hz <= 8000.0)) return bad(me + "poll_hz must be in [1, 8000]");
    if (!(m.jitter_us >= 0.0) || !std::isfinite(m.jitter_us)) return bad(me + "jitter_us must be >= 0");
    if (!(m.noise_fraction >= 0.0) || !std::isfinite(m.noise_fraction))
      return bad(me + "noise_fraction must be >= 0");
    if (!(m.scale_error > 0.0) || !std::isfinite(m.scale_error)) return bad(me + "scale_error must be > 0");
    if (!(m.dropout_probability >= 0.0 && m.dropout_probability < 1.0))
      return bad(me + "dropout_probability must be in [0, 1)");
  }
  return std::nullopt;
}

class SimulatorSource final : public Source {
 public:
  SimulatorSource(const SimulatedRobot& robot, const SimulationOptions& options)
      : options_(options), trajectory_(kSimulationStartUs * 1e-6) {
    for (std::size_t i = 0; i < robot.mice.size(); ++i)
      devices_.push_back(sim::device_info_for(robot.mice[i].truth, i));
    if ((error_ = check_robot(robot))) return;
    auto trajectory = sim::build_trajectory(options, kSimulationStartUs * 1e-6);
    if (!trajectory) {
      error_ = trajectory.error();
      return;
    }
    trajectory_ = std::move(trajectory).value();
    mice_.reserve(robot.mice.size());
    for (std::size_t i = 0; i < robot.mice.size(); ++i)
      mice_.emplace_back(robot.mice[i], robot.surface_scale, trajectory_, options.noise,
                         options.seed, static_cast<DeviceIndex>(i));
  }

  std::vector<DeviceInfo> devices() const override { return devices_; }

  Result<std::size_t> read(std::span<Frame> out) override {
    if (error_) return *error_;
    std::size_t n = 0;
    while (n < out.size()) {
      // The mouse polled next (few mice: a linear scan beats a heap).
      std::size_t next = 0;
      std::int64_t t_next = sim::MouseStream::kDone;
      for (std::size_t i = 0; i < mice_.size(); ++i) {
        if (mice_[i].next_t_us() < t_next) {
          t_next = mice_[i].next_t_us();
          next = i;
        }
      }
      if (t_next == sim::MouseStream::kDone) {
        at_end_ = true;
        break;
      }
      if (mice_[next].poll(out[n])) ++n;
    }
    return n;
  }

  bool at_end() const override { return at_end_; }

  std::string description() const override {
    return std::string("simulator ") + to_string(options_.scenario) + " (" +
           std::to_string(devices_.size()) + " mice, seed " + std::to_string(options_.seed) + ")";
  }

  std::vector<TimedPose> truth() const override {
    if (error_) return {};
    return trajectory_.sample(options_.truth_period_s);
  }

 private:
  SimulationOptions options_;
  sim::Trajectory trajectory_;  // before mice_: they refer to it
  std::vector<sim::MouseStream> mice_;
  std::vector<DeviceInfo> devices_;
  std::optional<Error> error_;
  bool at_end_ = false;
};

}  // namespace

const char* to_string(Scenario scenario) noexcept {
  for (const auto& [s, name] : kScenarioNames)
    if (s == scenario) return name;
  return "unknown";
}

Result<Scenario> parse_scenario(std::string_view name) {
  std::string known;
  for (const auto& [s, n] : kScenarioNames) {
    if (name == n) return s;
    known += known.empty() ? "" : ", ";
    known += n;
  }
  return Error{Errc::invalid_argument,
               "unknown scenario '" + std::string(name) + "' (expected one of " + known + ")"};
}

std::unique_ptr<Source> make_simulator(const SimulatedRobot& robot,
                                       const SimulationOptions& options) {
  return std::make_unique<SimulatorSource>(robot, options);
}

Calibration calibration_of(const SimulatedRobot& robot) {
  Calibration cal;
  cal.surface = "simulated";
  for (std::size_t i = 0; i < robot.mice.size(); ++i) {
    MouseModel m = robot.mice[i].truth;
    m.device = sim::device_ref_for(m, i);
    cal.mice.push_back(std::move(m));
  }
  return cal;
}

}  // namespace odomice
