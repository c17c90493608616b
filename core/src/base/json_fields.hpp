// SPDX-License-Identifier: MIT
// json_fields.hpp — field validation for the core's JSON files (internal).
//
// The calibration loader and the simulator's mice files check every field
// the same way and name it the same way in the error: "FILE: field
// mice[2].theta_rad must be finite". The checks throw FieldError inside the
// parse (deep nesting stays readable); parse_fields() is the one place that
// turns it — and any nlohmann exception — into an Error, so nothing throws
// across the core's API.
#pragma once

#include <cmath>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "odomice/error.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice::json_fields {

using nlohmann::json;

// Validation errors carry the JSON path of the offending field.
struct FieldError {
  std::string path;
  std::string expected;
};

inline const json& require(const json& obj, const std::string& path, const char* key) {
  auto it = obj.find(key);
  if (it == obj.end()) throw FieldError{path + key, "is missing"};
  return *it;
}

inline double finite_number(const json& v, const std::string& path) {
  if (!v.is_number()) throw FieldError{path, "must be a number"};
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw FieldError{path, "must be finite"};
  return x;
}

inline Vec2 vec2(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2) throw FieldError{path, "must be an array of 2 numbers"};
  return Vec2{finite_number(v[0], path + "[0]"), finite_number(v[1], path + "[1]")};
}

inline std::string optional_string(const json& obj, const std::string& path, const char* key) {
  auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return {};
  if (!it->is_string()) throw FieldError{path + key, "must be a string"};
  return it->get<std::string>();
}

// An optional number key of `obj` into `value` (left as is when absent);
// when present it must be finite and valid(v), else FieldError{.., expected}.
template <class Valid>
void optional_number(const json& obj, const std::string& path, const char* key, double& value, Valid valid,
                     const char* expected) {
  auto it = obj.find(key);
  if (it == obj.end()) return;
  const double v = finite_number(*it, path + key);
  if (!valid(v)) throw FieldError{path + key, expected};
  value = v;
}

// Runs parse() (which returns a T or throws FieldError / json::exception)
// and returns its value, or the error as "ORIGIN: field PATH EXPECTED".
template <class Parse>
auto parse_fields(const std::string& origin, Parse&& parse) -> Result<decltype(parse())> {
  try {
    return parse();
  } catch (const FieldError& e) {
    return Error{Errc::parse_error, origin + ": field " + e.path + " " + e.expected};
  } catch (const json::exception& e) {
    return Error{Errc::parse_error, origin + ": " + e.what()};
  }
}

}  // namespace odomice::json_fields
