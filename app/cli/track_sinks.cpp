// SPDX-License-Identifier: MIT
#include "track_sinks.hpp"

#include <cstdio>

#include "odomice/log.hpp"

namespace odomice::cli {

Result<EstimatorOptions> estimator_options(double period_ms, const std::string& method, bool no_outliers) {
  auto parsed = parse_method(method);
  if (!parsed) return std::move(parsed).error();
  EstimatorOptions options;
  options.period_s = period_ms * 1e-3;
  options.method = *parsed;
  options.reject_outliers = !no_outliers;
  return options;
}

PoseCsvSink::PoseCsvSink(std::FILE* out, std::size_t mouse_count, bool flush_rows)
    : out_(out), csv_(out, mouse_count), flush_rows_(flush_rows) {
  csv_.write_header();
  if (flush_rows_) std::fflush(out_);
}

void PoseCsvSink::on_step(const Step& step) {
  csv_.write(step);
  if (flush_rows_) std::fflush(out_);
}

void CoastWarning::on_step(const Step& step) {
  if (step.coasted) {
    if (begin_s_ < 0.0) begin_s_ = step.t_s - step.duration_s;
    end_s_ = step.t_s;
  } else if (begin_s_ >= 0.0) {
    report();
  }
}

void CoastWarning::on_finish() {
  if (begin_s_ >= 0.0) report();
}

void CoastWarning::report() {
  char text[200];
  std::snprintf(text, sizeof text,
                "no mouse could be trusted from %.2f s to %.2f s (all lifted, too fast or unplugged): "
                "the pose there continues the last motion and may be off",
                begin_s_, end_s_);
  log_warning(text);
  begin_s_ = -1.0;
}

}  // namespace odomice::cli
