// SPDX-License-Identifier: MIT
// The simulator as a Source: merges the mice's report streams in time order.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "fault_plan.hpp"
#include "mouse_stream.hpp"
#include "odomice/simulator.hpp"
#include "robot_checks.hpp"
#include "simulated_device.hpp"
#include "trajectory.hpp"

namespace odomice {
namespace {

constexpr std::array<std::pair<Scenario, const char*>, 9> kScenarioNames{{
    {Scenario::forward, "forward"},
    {Scenario::lateral, "lateral"},
    {Scenario::spin, "spin"},
    {Scenario::square, "square"},
    {Scenario::umbmark_cw, "umbmark-cw"},
    {Scenario::umbmark_ccw, "umbmark-ccw"},
    {Scenario::arcs, "arcs"},
    {Scenario::fast, "fast"},
    {Scenario::bumpy, "bumpy"},
}};

constexpr std::array<std::pair<SimulatedFault, const char*>, 4> kFaultNames{{
    {SimulatedFault::lifted, "lifted"},
    {SimulatedFault::over_speed, "over_speed"},
    {SimulatedFault::stalled, "stalled"},
    {SimulatedFault::patch, "patch"},
}};

class SimulatorSource final : public Source {
 public:
  SimulatorSource(const SimulatedRobot& robot, const SimulationOptions& options)
      : options_(options), trajectory_(kSimulationStartUs * 1e-6) {
    for (std::size_t i = 0; i < robot.mice.size(); ++i)
      devices_.push_back(sim::device_info_for(robot.mice[i].truth, i));
    if ((error_ = sim::check_robot(robot))) return;
    auto trajectory = sim::build_trajectory(options, kSimulationStartUs * 1e-6);
    if (!trajectory) {
      error_ = trajectory.error();
      return;
    }
    trajectory_ = std::move(trajectory).value();
    mice_.reserve(robot.mice.size());
    for (std::size_t i = 0; i < robot.mice.size(); ++i)
      mice_.emplace_back(robot.mice[i], robot.surface_scale, trajectory_, options.noise,
                         options.seed, static_cast<DeviceIndex>(i),
                         sim::plan_mouse_faults(robot, i, trajectory_, options));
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

const char* to_string(SimulatedFault fault) noexcept {
  for (const auto& [f, name] : kFaultNames)
    if (f == fault) return name;
  return "unknown";
}

std::vector<FaultInterval> simulated_faults(const SimulatedRobot& robot,
                                            const SimulationOptions& options) {
  std::vector<FaultInterval> out;
  if (sim::check_robot(robot)) return out;  // make_simulator's read() fails: no faults
  auto trajectory = sim::build_trajectory(options, kSimulationStartUs * 1e-6);
  if (!trajectory) return out;
  for (std::size_t i = 0; i < robot.mice.size(); ++i) {
    // The very plan the mouse's stream is given (SimulatorSource above).
    const sim::MouseFaultPlan plan = sim::plan_mouse_faults(robot, i, *trajectory, options);
    auto add = [&](SimulatedFault kind, const sim::TimeInterval& t, const sim::TimeInterval& lost) {
      out.push_back(FaultInterval{i, kind, t.begin_us, t.end_us, lost.begin_us, lost.end_us});
    };
    for (const sim::TimeInterval& t : plan.lifted) add(SimulatedFault::lifted, t, t);
    for (std::size_t k = 0; k < plan.over_speed.size(); ++k) {
      const sim::TimeInterval& lost = plan.past_limit[k];
      const sim::TimeInterval& t = plan.over_speed[k];
      add(SimulatedFault::over_speed, t, lost.end_us > lost.begin_us ? lost : sim::TimeInterval{t.begin_us, t.begin_us});
    }
    // A stall delays counts and a patch scales them: nothing is lost.
    for (const sim::TimeInterval& t : plan.stalled) add(SimulatedFault::stalled, t, {t.begin_us, t.begin_us});
    for (const sim::PatchCrossings& p : plan.patches)
      for (const sim::TimeInterval& t : p.inside) add(SimulatedFault::patch, t, {t.begin_us, t.begin_us});
  }
  std::stable_sort(out.begin(), out.end(), [](const FaultInterval& a, const FaultInterval& b) {
    return a.begin_us != b.begin_us ? a.begin_us < b.begin_us : a.mouse < b.mouse;
  });
  return out;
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
