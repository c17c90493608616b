// SPDX-License-Identifier: MIT
// The CLI's StepSinks (odomice/tracker.hpp) and the estimator options its
// tracking subcommands share.
#pragma once

#include <cstdio>
#include <string>

#include "odomice/estimator.hpp"
#include "odomice/pose_csv.hpp"
#include "odomice/tracker.hpp"

namespace odomice::cli {

// --period-ms, --method, --no-outliers (the method was checked by CLI11).
Result<EstimatorOptions> estimator_options(double period_ms, const std::string& method, bool no_outliers);

// One pose CSV row per step. `flush_rows`: each row flushed (a robot's
// runtime reads live rows through a pipe).
class PoseCsvSink final : public StepSink {
 public:
  PoseCsvSink(std::FILE* out, std::size_t mouse_count, bool flush_rows);
  void on_step(const Step& step) override;
  bool failed() const { return csv_.failed(); }

 private:
  std::FILE* out_;
  PoseCsvWriter csv_;
  bool flush_rows_;
};

// Warns (log_warning) once per span of steps in which no mouse could be
// trusted and the pose continued the last motion (Step::coasted): the
// pose there is a guess, and the user must know it — never silently wrong.
class CoastWarning final : public StepSink {
 public:
  void on_step(const Step& step) override;
  void on_finish() override;

 private:
  void report();
  double begin_s_ = -1.0, end_s_ = 0.0;
};

}  // namespace odomice::cli
