// odomice/simulator.hpp — the built-in simulated robot, a Source like any other.
//
// DESIGN.md §6 scenarios, driven on a robot carrying mice described in the
// calibration schema (their true θ, position, resolution) plus optional
// "simulation" keys for realism. The simulator knows the true trajectory
// (Source::truth()) and is deterministic for a given seed.
//
// Realism: integer counts with the sub-count remainder carried, USB polling
// at 125/500/1000 Hz with a random phase and jitter, no frame when a mouse did
// not move, count noise growing with distance, a surface scale factor, and
// faulty mice (wrong scale, dropouts).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/mouse_model.hpp"
#include "odomice/source.hpp"

namespace odomice {

enum class Scenario { forward, lateral, spin, square, umbmark_cw, umbmark_ccw, arcs };
const char* to_string(Scenario scenario) noexcept;
Result<Scenario> parse_scenario(std::string_view name);

struct SimulatedMouse {
  MouseModel truth;               // true mount and resolution
  double poll_hz = 125.0;         // USB polling rate
  double jitter_us = 50.0;        // std-dev of report-time jitter
  double noise_fraction = 0.0;    // count noise std-dev per sqrt(distance) (see .cpp)
  double scale_error = 1.0;       // faulty mouse: counts multiplied by this
  double dropout_probability = 0.0;  // faulty mouse: chance a report is lost
};

struct SimulatedRobot {
  std::vector<SimulatedMouse> mice;
  double surface_scale = 1.0;     // the surface stretches every mouse's counts
};

struct SimulationOptions {
  Scenario scenario = Scenario::arcs;
  std::uint64_t seed = 1;
  double distance_m = 0.55;       // forward / lateral push length
  double turns = 1.0;             // spin: signed full turns (CCW > 0)
  double side_m = 0.5;            // square / umbmark side
  double speed_m_s = 0.05;        // square / forward linear speed
  double turn_rate_rad_s = 0.05;  // square turn rate
  double duration_s = 0.0;        // arcs: 0 = default length (~2.5 m of arcs)
  bool noise = true;              // false: ideal mice (only quantisation)
};

// The default robot: 3–4 mice laid out like the paper's Table 1.
SimulatedRobot default_simulated_robot();

// Reads mice from a calibration-schema JSON file; per-mouse "simulation"
// objects may set poll_hz, jitter_us, noise_fraction, scale_error,
// dropout_probability; a top-level "simulation" may set surface_scale.
Result<SimulatedRobot> load_simulated_robot(const std::string& path);

std::unique_ptr<Source> make_simulator(const SimulatedRobot& robot,
                                       const SimulationOptions& options);

}  // namespace odomice
