// SPDX-License-Identifier: MIT
// odomice/calibration_export.hpp — saving a calibration result and exporting
// a calibration for a robot's own runtime.
//
//  - calibration_with_metadata(): the Calibration to save after a solve:
//    docs/design.md#calibration-json plus "method", "created" (ISO 8601
//    UTC), "axes_tied", "maneuvers" (kind, origin, measured value,
//    residual RMS overall and per mouse), "warnings" (their messages, as strings), and per mouse
//    "uncertainty" (1σ of theta_rad, position_m, counts_per_m; null where
//    unknown). They ride in Calibration::preserved_json, so
//    save_calibration() writes them and a later rewrite keeps them.
//  - export_calibration(): a self-contained C header (C99 and C++17), a
//    minimal JSON (that schema only) or a ROS 2 style YAML parameter file.
//    Each holds the format version and the FNV-1a 64 hash of the source
//    file's bytes: it identifies which calibration a firmware was built
//    from (not a security measure), and FNV-1a is a few lines that any
//    robot toolchain can recompute without a crypto library.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "odomice/calibration_solver.hpp"
#include "odomice/error.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice {

// The current time as "2024-05-01T12:34:56Z".
std::string iso8601_utc_now();

Calibration calibration_with_metadata(const CalibrationResult& result, const CalibrationInput& input,
                                      const std::string& created_utc);

enum class ExportFormat { c_header, json, yaml };
Result<ExportFormat> parse_export_format(std::string_view name);

std::uint64_t fnv1a64(std::string_view bytes) noexcept;

// `source_text` is the calibration file's content (hashed), `source_name`
// its name (shown in a comment).
std::string export_calibration(const Calibration& calibration, ExportFormat format,
                               std::string_view source_text, const std::string& source_name);

}  // namespace odomice
