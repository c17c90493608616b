// SPDX-License-Identifier: MIT
// odomice/pose_csv.hpp — poses as CSV (docs/design.md#pose-csv).
//
// Header `t_s,x_m,y_m,phi_rad` first; the estimator's rows add the fitted
// twist (`vx_m,vy_m,omega_rad`), then per calibrated mouse i (0-based, in
// calibration order) `residual_m_i` (m), `outlier_i` (0/1), `health_i` (the
// MouseHealth word: ok, outlier, silent, dropped, removed, saturated, noisy),
// and last `coasted` (1: no mouse was trusted, the pose continues the last
// motion — a guess). Columns are only ever appended: a reader that wants
// the pose takes the first four. One row per step; the last row is the
// final pose. Truth files (simulator) carry only the first four columns.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/pose.hpp"

namespace odomice {

struct Step;  // odomice/estimator.hpp

// Streams estimator steps as CSV rows to an open FILE* (not owned).
class PoseCsvWriter {
 public:
  PoseCsvWriter(std::FILE* out, std::size_t mouse_count);
  void write_header();
  void write(const Step& step);
  bool failed() const { return std::ferror(out_) != 0; }

 private:
  std::FILE* out_;
  std::size_t mouse_count_;
};

// Writes t_s,x_m,y_m,phi_rad rows (e.g. the simulator's truth) atomically.
Status write_pose_csv(const std::string& path, const std::vector<TimedPose>& poses);

// Bounds of read_pose_csv(), so a corrupt or hostile file cannot size an
// allocation: a longer line or more rows is a parse_error naming the line.
// 16 M rows (512 MiB of poses) is 4.4 hours of 1 kHz truth.
inline constexpr std::size_t kPoseCsvMaxLineBytes = 64 * 1024;
inline constexpr std::size_t kPoseCsvMaxRows = 16u << 20;

// Reads the first four columns of a pose CSV; the header must start with
// t_s,x_m,y_m,phi_rad. Errors name the file and line.
Result<std::vector<TimedPose>> read_pose_csv(const std::string& path);

}  // namespace odomice
