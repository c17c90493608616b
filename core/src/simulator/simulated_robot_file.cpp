// SPDX-License-Identifier: MIT
// Mice files: the calibration schema plus optional "simulation" objects.
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../base/json_fields.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/simulator.hpp"
#include "simulated_device.hpp"

namespace odomice {
namespace {

using nlohmann::json;
using namespace json_fields;

const json* simulation_object(const json& obj, const std::string& path) {
  auto it = obj.find("simulation");
  if (it == obj.end()) return nullptr;
  if (!it->is_object()) throw FieldError{path + "simulation", "must be an object"};
  return &*it;
}

// A misspelt key would silently leave its default: refuse it instead.
void reject_unknown_keys(const json& sim, const std::string& path,
                         std::initializer_list<const char*> known) {
  for (auto it = sim.begin(); it != sim.end(); ++it) {
    bool found = false;
    std::string list;
    for (const char* k : known) {
      found = found || it.key() == k;
      list += list.empty() ? k : std::string(", ") + k;
    }
    if (!found) throw FieldError{path + it.key(), "is not a simulation key (expected " + list + ")"};
  }
}

const json* optional_array(const json& obj, const std::string& path, const char* key) {
  auto it = obj.find(key);
  if (it == obj.end()) return nullptr;
  if (!it->is_array()) throw FieldError{path + key, "must be an array"};
  return &*it;
}

// [min, max] with lo <= min < max <= hi (or min <= max when `equal_ok`).
Vec2 range(const json& v, const std::string& path, double lo, double hi, bool equal_ok,
           const char* expected) {
  const Vec2 r = vec2(v, path);
  if (!(r.x >= lo && r.y <= hi && (equal_ok ? r.x <= r.y : r.x < r.y))) throw FieldError{path, expected};
  return r;
}

// "lift_offs": [{"t_s": 3.2, "duration_s": 0.3}, ...] on the stream clock.
std::vector<LiftOff> lift_offs(const json& list, const std::string& path) {
  std::vector<LiftOff> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string p = path + "[" + std::to_string(k) + "].";
    if (!list[k].is_object()) throw FieldError{path + "[" + std::to_string(k) + "]", "must be an object"};
    reject_unknown_keys(list[k], p, {"t_s", "duration_s"});
    LiftOff l;
    l.t_s = finite_number(require(list[k], p, "t_s"), p + "t_s");
    if (l.t_s < 0.0) throw FieldError{p + "t_s", "must be >= 0 (seconds on the stream clock, which starts at 1 s)"};
    l.duration_s = finite_number(require(list[k], p, "duration_s"), p + "duration_s");
    if (!(l.duration_s > 0.0 && l.duration_s <= 3600.0))
      throw FieldError{p + "duration_s", "must be a duration in (0, 3600] s"};
    out.push_back(l);
  }
  return out;
}

// "surface_patches": [{"x_m": [0.5, 1.0], "y_m": [-1, 1], "scale": 0.97}, ...]
std::vector<SurfacePatch> surface_patches(const json& list, const std::string& path) {
  std::vector<SurfacePatch> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string p = path + "[" + std::to_string(k) + "].";
    if (!list[k].is_object()) throw FieldError{path + "[" + std::to_string(k) + "]", "must be an object"};
    reject_unknown_keys(list[k], p, {"x_m", "y_m", "scale"});
    SurfacePatch patch;
    const Vec2 x = range(require(list[k], p, "x_m"), p + "x_m", -1e3, 1e3, false,
                         "must be [min, max] in metres with min < max");
    const Vec2 y = range(require(list[k], p, "y_m"), p + "y_m", -1e3, 1e3, false,
                         "must be [min, max] in metres with min < max");
    patch.x_min_m = x.x;
    patch.x_max_m = x.y;
    patch.y_min_m = y.x;
    patch.y_max_m = y.y;
    patch.scale = finite_number(require(list[k], p, "scale"), p + "scale");
    if (!(patch.scale >= 0.1 && patch.scale <= 10.0)) throw FieldError{p + "scale", "must be a number in [0.1, 10]"};
    out.push_back(patch);
  }
  return out;
}

void read_fault_keys(const json& sim, const std::string& p, SimulatedMouse& m) {
  optional_number(sim, p, "max_speed_mps", m.max_speed_mps, [](double v) { return v >= 0.0 && v <= 20.0; },
                  "must be a speed in [0, 20] m/s (0: no limit)");
  if (const json* list = optional_array(sim, p, "lift_offs")) m.lift_offs = lift_offs(*list, p + "lift_offs");
  optional_number(sim, p, "lift_off_rate_hz", m.lift_off_rate_hz, [](double v) { return v >= 0.0 && v <= 100.0; },
                  "must be a rate in [0, 100] Hz");
  if (auto it = sim.find("lift_off_duration_s"); it != sim.end()) {
    const Vec2 r = range(*it, p + "lift_off_duration_s", 1e-3, 60.0, true,
                         "must be [min, max] in seconds with 0.001 <= min <= max <= 60");
    m.lift_off_min_s = r.x;
    m.lift_off_max_s = r.y;
  }
  optional_number(sim, p, "noise_gain", m.noise_gain, [](double v) { return v > 0.0 && v <= 1000.0; },
                  "must be a number in (0, 1000]");
  optional_number(sim, p, "stall_rate_hz", m.stall_rate_hz, [](double v) { return v >= 0.0 && v <= 100.0; },
                  "must be a rate in [0, 100] Hz");
  optional_number(sim, p, "stall_s", m.stall_s, [](double v) { return v > 0.0 && v <= 10.0; },
                  "must be a duration in (0, 10] s");
}

void read_simulation_keys(const json& doc, SimulatedRobot& robot) {
  if (const json* sim = simulation_object(doc, "")) {
    reject_unknown_keys(*sim, "simulation.", {"surface_scale", "surface_patches"});
    optional_number(*sim, "simulation.", "surface_scale", robot.surface_scale,
                [](double v) { return v >= 0.5 && v <= 2.0; }, "must be a number in [0.5, 2]");
    if (const json* list = optional_array(*sim, "simulation.", "surface_patches"))
      robot.surface_patches = surface_patches(*list, "simulation.surface_patches");
  }
  const json& mice = doc.at("mice");  // validated by parse_calibration
  for (std::size_t i = 0; i < robot.mice.size(); ++i) {
    const std::string path = "mice[" + std::to_string(i) + "].";
    const json* sim = simulation_object(mice[i], path);
    if (!sim) continue;
    const std::string p = path + "simulation.";
    SimulatedMouse& m = robot.mice[i];
    reject_unknown_keys(*sim, p, {"poll_hz", "jitter_us", "noise_fraction", "scale_error",
                                  "dropout_probability", "max_speed_mps", "lift_offs",
                                  "lift_off_rate_hz", "lift_off_duration_s", "noise_gain",
                                  "stall_rate_hz", "stall_s"});
    optional_number(*sim, p, "poll_hz", m.poll_hz, [](double v) { return v >= 1.0 && v <= 8000.0; },
                "must be a polling rate in [1, 8000] Hz");
    optional_number(*sim, p, "jitter_us", m.jitter_us, [](double v) { return v >= 0.0; },
                "must be a number >= 0 (microseconds)");
    optional_number(*sim, p, "noise_fraction", m.noise_fraction,
                [](double v) { return v >= 0.0 && v <= 0.1; }, "must be a number in [0, 0.1]");
    optional_number(*sim, p, "scale_error", m.scale_error,
                [](double v) { return v >= 0.1 && v <= 10.0; }, "must be a number in [0.1, 10]");
    optional_number(*sim, p, "dropout_probability", m.dropout_probability,
                [](double v) { return v >= 0.0 && v < 1.0; }, "must be a probability in [0, 1)");
    read_fault_keys(*sim, p, m);
  }
}

}  // namespace

Result<SimulatedRobot> parse_simulated_robot(const std::string& json_text,
                                             const std::string& origin) {
  auto calibration = parse_calibration(json_text, origin);
  if (!calibration) return calibration.error();
  SimulatedRobot robot;
  for (std::size_t i = 0; i < calibration->mice.size(); ++i) {
    SimulatedMouse m;
    m.truth = calibration->mice[i];
    m.truth.device = sim::device_ref_for(m.truth, i);
    robot.mice.push_back(std::move(m));
  }
  // parse_calibration() accepted the text: it is valid JSON.
  return parse_fields(origin, [&] {
    read_simulation_keys(json::parse(json_text), robot);
    return std::move(robot);
  });
}

Result<SimulatedRobot> load_simulated_robot(const std::string& path) {
  auto text = read_calibration_text(path);  // bounded: kCalibrationMaxFileBytes
  if (!text) return std::move(text).error();
  return parse_simulated_robot(*text, path);
}

}  // namespace odomice
