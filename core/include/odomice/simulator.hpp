// SPDX-License-Identifier: MIT
// odomice/simulator.hpp — the built-in simulated robot, a Source like any other.
//
// The scenarios (docs/design.md#simulator), driven on a robot carrying mice described in the
// calibration schema (their true θ, position, resolution) plus optional
// "simulation" keys for realism. The simulator knows the true trajectory
// (Source::truth()) and is deterministic for a given seed.
//
// Realism: integer counts with the sub-count remainder carried, USB polling
// at 125/500/1000 Hz with a random phase and jitter, no frame when a mouse did
// not move, count noise growing with distance, a surface scale factor, and
// faulty mice (wrong scale, dropouts).
//
// Motion: every scenario is a chain of primitives (idle, straight, sideways,
// turn in place, circular arc), each with a constant body-twist direction and
// a trapezoidal speed profile from rest to rest, so the truth is exact (the
// SE(2) exponential of the distance done so far) and so is each mouse's
// robot-frame displacement. 0.2 s of idle open and close every scenario.
//
// Count noise (per mouse, per evdev axis): a random walk whose variance grows
// with the sensor's path length: after a path of L metres the accumulated
// error has std-dev noise_fraction · sqrt(L · 1 m), in metres along each axis
// (i.e. 1e-3 gives 1 mm after 1 m, 3.2 mm after 10 m). It is drawn per poll,
// so a mouse that does not move gets no noise (and sends nothing).
// SimulationOptions::noise = false removes the count noise only: polling
// jitter, scale_error, dropouts and surface_scale are properties of the robot
// and stay (set them to 0 / 1 in the mice file for a perfectly ideal mouse).
//
// Timing: mouse i is polled at t0 + phaseᵢ + k / poll_hz (phase uniform in one
// period, t0 = 1 s), each report stamped with Gaussian jitter (clamped to
// ±0.45 period, so a mouse's reports stay in order); the counts reported are
// the rounded cumulative counts up to that stamp minus those already
// reported, so no count is ever lost to quantisation. A dropped report loses
// its counts. Streams lazily: frames are made in read(); memory grows only
// with the trajectory's segments (one per ~3 s of driving, ~50 bytes per
// mouse each), and truth() (~100 poses per second) is computed on demand.
// Free driving (arcs) repeats a 2.55 m pattern that turns 180° per pass, so
// a long drive closes on itself every 2 passes, within a 1.75 m × 1.4 m box.
// fast is a match robot's drive (straights to 1.6 m/s at 2.5 m/s², turns in
// place to 5 rad/s at 18 rad/s² both ways, r 0.5 m arcs, a reverse), a
// ~13 s pass closing on itself within 2.5 m × 1.5 m; bumpy is the arcs
// pattern at 0.4 m/s over a mat with seams (SimulationOptions::seam_*).
//
// Real failures (issue 17), all off by default, each a key of the mice file:
// - lift-off (fixed `lift_offs`, random `lift_off_rate_hz` while the robot
//   drives, the bumpy drive's seams): the mouse sends nothing and its sensor
//   registers nothing — the motion is lost, like a dropout, not delayed;
// - tracking limit `max_speed_mps`: from 0.9 × it the sensor under-reads,
//   linearly to 5 % short at it, and past it it loses track (as lifted);
//   the speed is the sensor's own (translation + rotation) at each poll;
// - wrong height `noise_gain`: the count noise × the gain;
// - USB stall `stall_rate_hz` / `stall_s`: no poll for stall_s, then the
//   next poll reports every count held — nothing is lost, only late;
// - surface patch (SimulatedRobot::surface_patches, world frame with the
//   robot starting at the origin facing +x): a sensor over it counts
//   `scale` times as much while it is there.
// simulated_faults() lists every such interval; the streams are made from
// the same plan, so no frame of a mouse falls in its lifted or stalled
// intervals. Their random draws use engines of their own: a robot without
// fault keys streams bit for bit what it did before they existed. The plan
// is made when the source is: memory grows with the fault intervals too, and
// with surface patches or seams each sensor's path is stepped by its
// distance to the nearest edge (at least 1 mm): an hour of the bumpy drive
// with 4 mice plans in 0.2 s.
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

enum class Scenario { forward, lateral, spin, square, umbmark_cw, umbmark_ccw, arcs, fast, bumpy };
const char* to_string(Scenario scenario) noexcept;
Result<Scenario> parse_scenario(std::string_view name);

// A fixed interval in which a mouse is off the surface (sends nothing; the
// motion in it is lost). t_s on the stream clock (that of Source::truth(),
// which starts at 1 s: kSimulationStartUs).
struct LiftOff {
  double t_s = 0.0;
  double duration_s = 0.0;
};

struct SimulatedMouse {
  MouseModel truth;               // true mount and resolution
  double poll_hz = 125.0;         // USB polling rate
  double jitter_us = 50.0;        // std-dev of report-time jitter
  double noise_fraction = 0.0;    // count noise std-dev per sqrt(distance) (see .cpp)
  double scale_error = 1.0;       // faulty mouse: counts multiplied by this
  double dropout_probability = 0.0;  // faulty mouse: chance a report is lost
  // Real failures (issue "Mice that fail the way real mice fail"):
  double max_speed_mps = 0.0;     // true tracking limit (0: none): under-reads
                                  // from 0.9 × it (−5 % at it), loses track past it
  std::vector<LiftOff> lift_offs;     // fixed lift-offs
  double lift_off_rate_hz = 0.0;      // random lift-offs (Poisson, while driving) ...
  double lift_off_min_s = 0.1;        // ... lasting uniformly between these
  double lift_off_max_s = 0.5;
  double noise_gain = 1.0;        // wrong height: count noise multiplied by this
  double stall_rate_hz = 0.0;     // USB stalls (Poisson): no polls for stall_s,
  double stall_s = 0.05;          // then the held counts come in one report
};

// A region of the playfield (world frame, metres) where the surface reads
// differently: a mouse whose sensor is inside counts `scale` times as many.
struct SurfacePatch {
  double x_min_m = 0.0, x_max_m = 0.0;
  double y_min_m = 0.0, y_max_m = 0.0;
  double scale = 1.0;
};

struct SimulatedRobot {
  std::vector<SimulatedMouse> mice;
  double surface_scale = 1.0;     // the surface stretches every mouse's counts
  std::vector<SurfacePatch> surface_patches;
};

struct SimulationOptions {
  Scenario scenario = Scenario::arcs;
  std::uint64_t seed = 1;
  double distance_m = 0.55;       // forward / lateral push length
  double turns = 1.0;             // spin: signed full turns (CCW > 0)
  double side_m = 0.5;            // square / umbmark side
  double speed_m_s = 0.05;        // square / umbmark linear speed
  double turn_rate_rad_s = 0.05;  // square / umbmark turn rate
  double duration_s = 0.0;        // arcs, fast, bumpy: 0 = the default length
                                  // (arcs ~2.5 m, fast 20 s, bumpy 30 s)
  bool noise = true;              // false: no count noise (see above)
  // Added by the simulator area (defaults as the paper's experiments):
  double push_speed_m_s = 0.1;    // forward / lateral push speed
  double spin_rate_rad_s = 0.5;   // spin turn rate
  double arcs_speed_m_s = 0.2;    // arcs: typical linear speed
  double accel_m_s2 = 0.25;       // linear acceleration of every profile
  double angular_accel_rad_s2 = 1.0;  // angular acceleration of every profile
  double idle_s = 0.2;            // still time at the start and at the end
  double truth_period_s = 0.01;   // spacing of truth() poses (plus the end)
  // The bumpy drive's mat seams: world lines x, y = (k + ½)·seam_spacing_m;
  // a sensor within seam_half_width_m of one is off the surface (for at
  // most 0.2 s: along a seam it refocuses on the mat beside it).
  double seam_spacing_m = 0.5;
  double seam_half_width_m = 0.015;
};

// What the simulator did wrong on purpose, for scoring detection: one
// interval per fault of one mouse, on the stream clock (µs, like Frame::t_us).
enum class SimulatedFault : std::uint8_t {
  lifted,      // off the surface (fixed, random or a seam of the bumpy drive)
  over_speed,  // sensor speed above 0.9 × its max_speed_mps
  stalled,     // USB stall: reports held
  patch,       // sensor over a surface patch
};
const char* to_string(SimulatedFault fault) noexcept;
struct FaultInterval {
  std::size_t mouse = 0;  // index into SimulatedRobot::mice
  SimulatedFault kind = SimulatedFault::lifted;
  std::int64_t begin_us = 0, end_us = 0;  // [begin, end): a poll at end_us is outside
  // The part in which the mouse sends nothing and its motion is lost:
  // lifted, the whole interval; over_speed, where the sensor is past the
  // limit itself; stalled and patch, none (a stall delays counts, a patch
  // scales them). None: lost_begin_us == lost_end_us == begin_us.
  std::int64_t lost_begin_us = 0, lost_end_us = 0;
};
// Every fault interval of the run make_simulator(robot, options) streams
// (deterministic for the seed), in time order of begin_us (then mouse).
// Overlapping intervals of one mouse and kind are merged; one per patch
// crossed. Empty when the robot or the options are invalid (read() fails).
std::vector<FaultInterval> simulated_faults(const SimulatedRobot& robot,
                                            const SimulationOptions& options);

// The stream's clock starts here: truth()'s t_s == Frame::t_us / 1e6.
inline constexpr std::int64_t kSimulationStartUs = 1'000'000;

// The default robot: 3–4 mice laid out like the paper's Table 1.
SimulatedRobot default_simulated_robot();

// Reads mice from a calibration-schema JSON file; per-mouse "simulation"
// objects may set poll_hz, jitter_us, noise_fraction, scale_error,
// dropout_probability, and the failures max_speed_mps, lift_offs
// ([{"t_s", "duration_s"}]), lift_off_rate_hz, lift_off_duration_s
// ([min, max]), noise_gain, stall_rate_hz, stall_s; a top-level
// "simulation" may set surface_scale and surface_patches
// ([{"x_m": [min, max], "y_m": [min, max], "scale"}]). Unknown keys there are
// refused (a misspelt fault would silently be healthy).
// Bad values give Errc::parse_error naming the file and the field. Device
// fields left empty are filled as devices() reports them: port "sim-N", name
// "odomice simulated mouse N", node "/dev/input/sim-N" (N from 1).
Result<SimulatedRobot> load_simulated_robot(const std::string& path);
Result<SimulatedRobot> parse_simulated_robot(const std::string& json_text,
                                             const std::string& origin);

// The calibration a perfect calibration procedure would find: the true mice.
Calibration calibration_of(const SimulatedRobot& robot);

// Invalid options (non-finite or non-positive speeds, no mice) do not fail
// here: the returned source's read() reports Errc::invalid_argument.

std::unique_ptr<Source> make_simulator(const SimulatedRobot& robot,
                                       const SimulationOptions& options);

}  // namespace odomice
