// SPDX-License-Identifier: MIT
// odomice/calibration_file.hpp — reading and writing calibration JSON.
//
// Format: docs/design.md#calibration-json ("format": "odomice-calibration", "version": 1).
// Loading validates every field: an error names the file, the JSON path of
// the field (e.g. mice[1].counts_per_m[0]) and what was expected. Values must
// be finite; resolutions strictly positive. Keys we do not know are kept in
// Calibration::preserved_json and written back by save_calibration.
// Saving is atomic: a temporary file in the same directory, fsync, rename.
#pragma once

#include <cstddef>
#include <string>

#include "odomice/error.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice {

inline constexpr const char* kCalibrationFormat = "odomice-calibration";
inline constexpr int kCalibrationVersion = 1;

// Bounds checked on load (a corrupt or hostile file is rejected naming the
// field, never sizes an allocation or reaches the estimator). The value
// bounds are far beyond any real robot; a position in millimetres instead
// of metres (78.2 for 0.0782) is caught by the 10 m bound.
inline constexpr std::size_t kCalibrationMaxFileBytes = 1 << 20;  // whole file; ~300 bytes per mouse
inline constexpr std::size_t kCalibrationMaxDepth = 32;           // JSON nesting (unknown keys included)
inline constexpr std::size_t kCalibrationMaxMice = 64;            // = kRecordingMaxDevices
inline constexpr double kCalibrationMaxAbsThetaRad = 4 * 3.14159265358979323846;  // two turns either way
inline constexpr double kCalibrationMaxAbsPositionM = 10.0;       // sensor from the robot origin, per axis
inline constexpr double kCalibrationMinCountsPerM = 100.0;        // 2.5 DPI: no mouse is coarser
inline constexpr double kCalibrationMaxCountsPerM = 1.0e7;        // 254,000 DPI: no mouse is finer
inline constexpr double kCalibrationMinMaxSpeedMps = 0.05;        // max_speed_mps: a sensor that ...
inline constexpr double kCalibrationMaxMaxSpeedMps = 20.0;        // ... tracks at least a walking pace

Result<Calibration> load_calibration(const std::string& path);

// The bytes of a calibration-schema file, at most kCalibrationMaxFileBytes
// (a larger file is a parse_error, refused without being read whole); what
// load_calibration parses. For callers that need the text itself (export
// hashes it, the simulator reads extra keys).
Result<std::string> read_calibration_text(const std::string& path);
Result<Calibration> parse_calibration(const std::string& json_text, const std::string& origin);

std::string serialize_calibration(const Calibration& calibration);
Status save_calibration(const Calibration& calibration, const std::string& path);

}  // namespace odomice
