// SPDX-License-Identifier: MIT
// odomice/umbmark.hpp — Borenstein's UMBmark check of a calibration.
//
// UMBmark (Borenstein & Feng, 1994/1996): drive a square (side typically
// 0.5–4 m) clockwise and counter-clockwise, several runs each, starting from
// a marked pose; at the end, measure where the robot really stopped. For each
// run the end error is
//     ε = estimated end − measured true end        (x, y, in the start frame)
// (Borenstein writes ε = x_abs − x_calc; we use estimated − measured as
// DESIGN/issue 6 ask, which only flips the sign of each centre). Per
// direction the centre of gravity of the errors is
//     (x_cg, y_cg) = (1/n) Σ ε,    r_cg = √(x_cg² + y_cg²)
// and the measure of systematic odometry error is
//     E_max,syst = max(r_cg,cw, r_cg,ccw).
// Systematic errors (wrong scale, wrong mount angle) move all runs of one
// direction the same way; random errors only spread them around the centre.
//
// The result is kept in the calibration file under the top-level key
// "umbmark" (Calibration::preserved_json: it survives every rewrite):
//   {"runs": [{"direction": "cw", "estimated_end_m": [x, y],
//              "measured_end_m": [x, y], "error_m": [x, y]}, ...],
//    "cg_cw_m": [x, y], "cg_ccw_m": [x, y], "r_cg_cw_m": r, "r_cg_ccw_m": r,
//    "e_max_syst_m": e, "side_m": L, "checked": "2026-12-12T10:00:00Z"}
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/mouse_model.hpp"
#include "odomice/pose.hpp"
#include "odomice/source.hpp"

namespace odomice {

enum class UmbmarkDirection { cw, ccw };
const char* to_string(UmbmarkDirection direction) noexcept;  // "cw" / "ccw"

struct UmbmarkRun {
  UmbmarkDirection direction = UmbmarkDirection::cw;
  Vec2 estimated_end_m;  // odometry's end position, start frame
  Vec2 measured_end_m;   // where the robot truly stopped (tape measure), start frame
};

struct UmbmarkResult {
  std::vector<UmbmarkRun> runs;
  std::vector<Vec2> error_m;  // per run: estimated − measured
  Vec2 cg_cw_m, cg_ccw_m;     // centres of gravity of the errors per direction
  double r_cg_cw_m = 0.0, r_cg_ccw_m = 0.0;
  double e_max_syst_m = 0.0;  // max(r_cg_cw_m, r_cg_ccw_m)
  double side_m = 0.0;        // the square's side (for the record; 0 = unknown)
  std::string checked;        // ISO 8601 UTC time of the check (may be empty)
};

// Needs at least one run of each direction and finite numbers
// (Errc::invalid_argument naming the run otherwise).
Result<UmbmarkResult> evaluate_umbmark(const std::vector<UmbmarkRun>& runs, double side_m = 0.0);

// The odometry of one UMBmark run: tracks `source` to its end with the
// calibration (devices matched as `odomice track` does) and returns the
// final pose, which is the end in the start frame (tracking starts at 0).
Result<Pose2> track_end_pose(Source& source, const Calibration& calibration);

// Frame-by-frame version for live mice and wizards: push frames, read the
// end pose when the run is over.
class UmbmarkRunTracker {
 public:
  // Errc::device_mismatch when fewer than two devices match a calibrated
  // mouse (match_devices()).
  static Result<UmbmarkRunTracker> create(const Calibration& calibration,
                                          const std::vector<DeviceInfo>& devices);
  UmbmarkRunTracker(UmbmarkRunTracker&&) noexcept;
  UmbmarkRunTracker& operator=(UmbmarkRunTracker&&) noexcept;
  ~UmbmarkRunTracker();

  void push(const Frame& frame);
  Pose2 pose() const noexcept;  // so far
  Pose2 finish();               // emits the last steps; the end pose

 private:
  struct Impl;
  explicit UmbmarkRunTracker(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Writes `result` under "umbmark" into the calibration's preserved keys
// (replacing an earlier check); the other keys are untouched.
Calibration with_umbmark(const Calibration& calibration, const UmbmarkResult& result);

// The check kept in a calibration, if any. A malformed "umbmark" key is
// Errc::parse_error naming the field.
Result<std::optional<UmbmarkResult>> umbmark_of(const Calibration& calibration);

}  // namespace odomice
