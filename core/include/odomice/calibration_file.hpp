// odomice/calibration_file.hpp — reading and writing calibration JSON.
//
// Format: DESIGN.md §5 ("format": "odomice-calibration", "version": 1).
// Loading validates every field: an error names the file, the JSON path of
// the field (e.g. mice[1].counts_per_m[0]) and what was expected. Values must
// be finite; resolutions strictly positive. Keys we do not know are kept in
// Calibration::preserved_json and written back by save_calibration.
// Saving is atomic: a temporary file in the same directory, fsync, rename.
#pragma once

#include <string>

#include "odomice/error.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice {

inline constexpr const char* kCalibrationFormat = "odomice-calibration";
inline constexpr int kCalibrationVersion = 1;

Result<Calibration> load_calibration(const std::string& path);
Result<Calibration> parse_calibration(const std::string& json_text, const std::string& origin);

std::string serialize_calibration(const Calibration& calibration);
Status save_calibration(const Calibration& calibration, const std::string& path);

// Writes `contents` to `path` atomically (temp file + fsync + rename).
Status write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace odomice
