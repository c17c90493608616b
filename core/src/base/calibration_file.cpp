#include "odomice/calibration_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace odomice {
namespace {

using nlohmann::json;

// Validation errors carry the JSON path of the offending field.
struct FieldError {
  std::string path;
  std::string expected;
};

const json& require(const json& obj, const std::string& path, const char* key) {
  auto it = obj.find(key);
  if (it == obj.end()) throw FieldError{path + key, "is missing"};
  return *it;
}

double finite_number(const json& v, const std::string& path) {
  if (!v.is_number()) throw FieldError{path, "must be a number"};
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw FieldError{path, "must be finite"};
  return x;
}

Vec2 vec2(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2) throw FieldError{path, "must be an array of 2 numbers"};
  return Vec2{finite_number(v[0], path + "[0]"), finite_number(v[1], path + "[1]")};
}

std::string optional_string(const json& obj, const std::string& path, const char* key) {
  auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return {};
  if (!it->is_string()) throw FieldError{path + key, "must be a string"};
  return it->get<std::string>();
}

MouseModel parse_mouse(const json& m, const std::string& path) {
  if (!m.is_object()) throw FieldError{path, "must be an object"};
  MouseModel mouse;
  const json& dev = require(m, path + ".", "device");
  if (!dev.is_object()) throw FieldError{path + ".device", "must be an object"};
  mouse.device.port = optional_string(dev, path + ".device.", "port");
  mouse.device.name = optional_string(dev, path + ".device.", "name");
  mouse.device.node = optional_string(dev, path + ".device.", "node");
  mouse.theta_rad = finite_number(require(m, path + ".", "theta_rad"), path + ".theta_rad");
  mouse.position_m = vec2(require(m, path + ".", "position_m"), path + ".position_m");
  // Resolutions are positive; below 100 counts/m (0.25 DPI) is no mouse.
  mouse.counts_per_m = vec2(require(m, path + ".", "counts_per_m"), path + ".counts_per_m");
  if (!(mouse.counts_per_m.x >= 100.0))
    throw FieldError{path + ".counts_per_m[0]", "must be a resolution >= 100 counts per metre"};
  if (!(mouse.counts_per_m.y >= 100.0))
    throw FieldError{path + ".counts_per_m[1]", "must be a resolution >= 100 counts per metre"};
  return mouse;
}

Calibration parse(const json& doc) {
  if (!doc.is_object()) throw FieldError{"(top level)", "must be a JSON object"};
  const json& format = require(doc, "", "format");
  if (format != kCalibrationFormat)
    throw FieldError{"format", std::string("must be \"") + kCalibrationFormat + "\""};
  const json& version = require(doc, "", "version");
  if (!version.is_number_integer() || version.get<int>() != kCalibrationVersion)
    throw FieldError{"version", "must be " + std::to_string(kCalibrationVersion)};
  Calibration cal;
  cal.surface = optional_string(doc, "", "surface");
  const json& mice = require(doc, "", "mice");
  if (!mice.is_array() || mice.empty()) throw FieldError{"mice", "must be a non-empty array"};
  for (std::size_t i = 0; i < mice.size(); ++i)
    cal.mice.push_back(parse_mouse(mice[i], "mice[" + std::to_string(i) + "]"));
  for (std::size_t i = 0; i < cal.mice.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (!cal.mice[i].device.port.empty() && cal.mice[i].device.port == cal.mice[j].device.port)
        throw FieldError{"mice[" + std::to_string(i) + "].device.port",
                         "must be unique (same port as mice[" + std::to_string(j) + "])"};
  cal.preserved_json = doc.dump();
  return cal;
}

}  // namespace

Result<Calibration> parse_calibration(const std::string& json_text, const std::string& origin) {
  json doc = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) {
    // Re-parse with exceptions only to get nlohmann's byte position.
    try {
      const json unused = json::parse(json_text);
      (void)unused;
    } catch (const json::parse_error& e) {
      // nlohmann reports a byte offset; people read files by line.
      const std::size_t end = std::min<std::size_t>(e.byte, json_text.size());
      std::size_t line = 1, column = 1;
      for (std::size_t i = 0; i + 1 < end; ++i) {
        if (json_text[i] == '\n') { ++line; column = 1; } else { ++column; }
      }
      return Error{Errc::parse_error, origin + ":" + std::to_string(line) + ":" +
                                          std::to_string(column) + ": not valid JSON"};
    }
    return Error{Errc::parse_error, origin + ": not valid JSON"};
  }
  try {
    return parse(doc);
  } catch (const FieldError& e) {
    return Error{Errc::parse_error, origin + ": field " + e.path + " " + e.expected};
  } catch (const json::exception& e) {
    return Error{Errc::parse_error, origin + ": " + e.what()};
  }
}

Result<Calibration> load_calibration(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{Errc::not_found, path + ": cannot open calibration file"};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_calibration(text.str(), path);
}

std::string serialize_calibration(const Calibration& cal) {
  json doc = json::object();
  if (!cal.preserved_json.empty()) {
    json kept = json::parse(cal.preserved_json, nullptr, false);
    if (kept.is_object()) doc = std::move(kept);
  }
  json old_mice = doc.contains("mice") && doc["mice"].is_array() ? doc["mice"] : json::array();
  doc["format"] = kCalibrationFormat;
  doc["version"] = kCalibrationVersion;
  doc["surface"] = cal.surface;
  json mice = json::array();
  for (std::size_t i = 0; i < cal.mice.size(); ++i) {
    const MouseModel& m = cal.mice[i];
    json jm = i < old_mice.size() && old_mice[i].is_object() ? old_mice[i] : json::object();
    json dev = jm.contains("device") && jm["device"].is_object() ? jm["device"] : json::object();
    dev["port"] = m.device.port;
    dev["name"] = m.device.name;
    dev["node"] = m.device.node;
    jm["device"] = dev;
    jm["theta_rad"] = m.theta_rad;
    jm["position_m"] = {m.position_m.x, m.position_m.y};
    jm["counts_per_m"] = {m.counts_per_m.x, m.counts_per_m.y};
    mice.push_back(std::move(jm));
  }
  doc["mice"] = std::move(mice);
  return doc.dump(2) + "\n";
}

Status save_calibration(const Calibration& calibration, const std::string& path) {
  return write_file_atomically(path, serialize_calibration(calibration));
}

}  // namespace odomice
