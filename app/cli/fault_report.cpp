// SPDX-License-Identifier: MIT
#include "fault_report.hpp"

#include <array>
#include <cstdio>

#include "odomice/atomic_file.hpp"

namespace odomice::cli {
namespace {

constexpr std::array<SimulatedFault, 4> kKinds{SimulatedFault::lifted, SimulatedFault::over_speed,
                                               SimulatedFault::stalled, SimulatedFault::patch};

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

// "7 lift-offs (1.9 s)"; over-speed reads better as a total time alone.
std::string part(SimulatedFault kind, std::size_t count, double total_s) {
  const bool one = count == 1;
  switch (kind) {
    case SimulatedFault::lifted:
      return std::to_string(count) + (one ? " lift-off (" : " lift-offs (") + seconds(total_s) + ")";
    case SimulatedFault::over_speed: return "over speed " + seconds(total_s);
    case SimulatedFault::stalled:
      return std::to_string(count) + (one ? " stall (" : " stalls (") + seconds(total_s) + ")";
    case SimulatedFault::patch:
      return std::to_string(count) + (one ? " patch crossing (" : " patch crossings (") + seconds(total_s) + ")";
  }
  return {};
}

}  // namespace

Status write_faults_csv(const std::string& path, const std::vector<FaultInterval>& faults) {
  std::string text = "mouse,kind,begin_s,end_s\n";
  char line[96];
  for (const FaultInterval& f : faults) {
    std::snprintf(line, sizeof line, "%zu,%s,%.6f,%.6f\n", f.mouse + 1, to_string(f.kind),
                  static_cast<double>(f.begin_us) * 1e-6, static_cast<double>(f.end_us) * 1e-6);
    text += line;
  }
  return write_file_atomically(path, text);
}

std::string fault_summary(const std::vector<FaultInterval>& faults, std::size_t mouse_count) {
  std::string out;
  for (std::size_t m = 0; m < mouse_count; ++m) {
    std::string parts;
    for (SimulatedFault kind : kKinds) {
      std::size_t count = 0;
      double total_s = 0.0;
      for (const FaultInterval& f : faults)
        if (f.mouse == m && f.kind == kind) {
          ++count;
          total_s += static_cast<double>(f.end_us - f.begin_us) * 1e-6;
        }
      if (count == 0) continue;
      parts += (parts.empty() ? "" : ", ") + part(kind, count, total_s);
    }
    if (parts.empty()) continue;
    out += (out.empty() ? "mouse " : "; mouse ") + std::to_string(m + 1) + ": " + parts;
  }
  return out;
}

}  // namespace odomice::cli
