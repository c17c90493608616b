#include "track_sinks.hpp"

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

}  // namespace odomice::cli
