// Mice files: the calibration schema plus optional "simulation" objects.
#include <cmath>
#include <initializer_list>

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

void read_simulation_keys(const json& doc, SimulatedRobot& robot) {
  if (const json* sim = simulation_object(doc, "")) {
    reject_unknown_keys(*sim, "simulation.", {"surface_scale"});
    optional_number(*sim, "simulation.", "surface_scale", robot.surface_scale,
                [](double v) { return v >= 0.5 && v <= 2.0; }, "must be a number in [0.5, 2]");
  }
  const json& mice = doc.at("mice");  // validated by parse_calibration
  for (std::size_t i = 0; i < robot.mice.size(); ++i) {
    const std::string path = "mice[" + std::to_string(i) + "].";
    const json* sim = simulation_object(mice[i], path);
    if (!sim) continue;
    const std::string p = path + "simulation.";
    SimulatedMouse& m = robot.mice[i];
    reject_unknown_keys(*sim, p, {"poll_hz", "jitter_us", "noise_fraction", "scale_error",
                                  "dropout_probability"});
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
