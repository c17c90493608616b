// SPDX-License-Identifier: MIT
#include "odomice/calibration_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "json_fields.hpp"
#include "odomice/atomic_file.hpp"

namespace odomice {
namespace {

using nlohmann::json;
using namespace json_fields;

MouseModel parse_mouse(const json& m, const std::string& path) {
  if (!m.is_object()) throw FieldError{path, "must be an object"};
  MouseModel mouse;
  const json& dev = require(m, path + ".", "device");
  if (!dev.is_object()) throw FieldError{path + ".device", "must be an object"};
  mouse.device.port = optional_string(dev, path + ".device.", "port");
  mouse.device.name = optional_string(dev, path + ".device.", "name");
  mouse.device.node = optional_string(dev, path + ".device.", "node");
  mouse.theta_rad = finite_number(require(m, path + ".", "theta_rad"), path + ".theta_rad");
  if (std::fabs(mouse.theta_rad) > kCalibrationMaxAbsThetaRad)
    throw FieldError{path + ".theta_rad", "must be an angle within ±4π rad"};
  mouse.position_m = vec2(require(m, path + ".", "position_m"), path + ".position_m");
  for (int k = 0; k < 2; ++k)
    if (std::fabs(k == 0 ? mouse.position_m.x : mouse.position_m.y) > kCalibrationMaxAbsPositionM)
      throw FieldError{path + ".position_m[" + std::to_string(k) + "]",
                       "must be within ±10 m of the robot origin (metres, not millimetres)"};
  // Resolutions are positive; below 100 counts/m (2.5 DPI) or above 1e7
  // counts/m (254,000 DPI) is no mouse.
  mouse.counts_per_m = vec2(require(m, path + ".", "counts_per_m"), path + ".counts_per_m");
  for (int k = 0; k < 2; ++k) {
    const double c = k == 0 ? mouse.counts_per_m.x : mouse.counts_per_m.y;
    if (!(c >= kCalibrationMinCountsPerM && c <= kCalibrationMaxCountsPerM))
      throw FieldError{path + ".counts_per_m[" + std::to_string(k) + "]",
                       "must be a resolution from 100 to 1e7 counts per metre"};
  }
  if (auto it = m.find("max_speed_mps"); it != m.end()) {
    const double v = finite_number(*it, path + ".max_speed_mps");
    if (!(v >= kCalibrationMinMaxSpeedMps && v <= kCalibrationMaxMaxSpeedMps))
      throw FieldError{path + ".max_speed_mps",
                       "must be a sensor tracking speed from 0.05 to 20 m/s"};
    mouse.max_speed_mps = v;
  }
  return mouse;
}

Calibration parse(const json& doc) {
  if (!doc.is_object()) throw FieldError{"(top level)", "must be a JSON object"};
  const json& format = require(doc, "", "format");
  if (format != kCalibrationFormat)
    throw FieldError{"format", std::string("must be \"") + kCalibrationFormat + "\""};
  const json& version = require(doc, "", "version");
  if (!version.is_number_integer() || version != kCalibrationVersion)
    throw FieldError{"version", "must be " + std::to_string(kCalibrationVersion)};
  Calibration cal;
  cal.surface = optional_string(doc, "", "surface");
  const json& mice = require(doc, "", "mice");
  if (!mice.is_array() || mice.empty()) throw FieldError{"mice", "must be a non-empty array"};
  if (mice.size() > kCalibrationMaxMice)
    throw FieldError{"mice", "must hold at most " + std::to_string(kCalibrationMaxMice) + " mice"};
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

// "LINE:COLUMN" of the byte before `end` (nlohmann reports byte offsets;
// people read files by line).
std::string line_column(const std::string& text, std::size_t end) {
  end = std::min(end, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < end; ++i) {
    if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// The byte offset where arrays/objects nest deeper than `max_depth`, or npos.
// Checked before parsing because dump() (used to keep unknown keys) recurses
// once per level: a file of 100,000 '[' would overflow the stack.
std::size_t too_deep_at(const std::string& text, std::size_t max_depth) {
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i + 1;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string::npos;
}

}  // namespace

Result<Calibration> parse_calibration(const std::string& json_text, const std::string& origin) {
  if (json_text.size() > kCalibrationMaxFileBytes)
    return Error{Errc::parse_error, origin + ": larger than " + std::to_string(kCalibrationMaxFileBytes) +
                                        " bytes (not a calibration file?)"};
  if (const std::size_t at = too_deep_at(json_text, kCalibrationMaxDepth); at != std::string::npos)
    return Error{Errc::parse_error, origin + ":" + line_column(json_text, at) + ": JSON nested deeper than " +
                                        std::to_string(kCalibrationMaxDepth) + " levels"};
  json doc = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) {
    // Re-parse with exceptions only to get nlohmann's byte position.
    try {
      const json unused = json::parse(json_text);
      (void)unused;
    } catch (const json::parse_error& e) {
      return Error{Errc::parse_error, origin + ":" + line_column(json_text, e.byte) + ": not valid JSON"};
    } catch (const json::exception& e) {  // e.g. out_of_range: a number like 1e400
      return Error{Errc::parse_error, origin + ": not valid JSON (" + e.what() + ")"};
    }
    return Error{Errc::parse_error, origin + ": not valid JSON"};
  }
  return parse_fields(origin, [&doc] { return parse(doc); });
}

Result<std::string> read_calibration_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{Errc::not_found, path + ": cannot open calibration file"};
  // Read at most one byte past the limit: a huge file is refused, not loaded.
  std::string text(kCalibrationMaxFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) return Error{Errc::io_error, path + ": read failed"};
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kCalibrationMaxFileBytes)
    return Error{Errc::parse_error, path + ": larger than " + std::to_string(kCalibrationMaxFileBytes) +
                                        " bytes (not a calibration file?)"};
  return text;
}

Result<Calibration> load_calibration(const std::string& path) {
  auto text = read_calibration_text(path);
  if (!text) return std::move(text).error();
  return parse_calibration(*text, path);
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
    if (m.max_speed_mps != kDefaultMaxSensorSpeedMps)
      jm["max_speed_mps"] = m.max_speed_mps;
    else
      jm.erase("max_speed_mps");
    mice.push_back(std::move(jm));
  }
  doc["mice"] = std::move(mice);
  return doc.dump(2) + "\n";
}

Status save_calibration(const Calibration& calibration, const std::string& path) {
  return write_file_atomically(path, serialize_calibration(calibration));
}

}  // namespace odomice
