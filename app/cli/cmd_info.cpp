// SPDX-License-Identifier: MIT
// odomice info: per-device statistics of a recording (docs/design.md#command-line).
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "odomice/recording.hpp"
#include "recording_summary.hpp"

namespace odomice::cli {
namespace {

void print_json(const std::vector<DeviceSummary>& devices) {
  nlohmann::json doc;
  doc["devices"] = nlohmann::json::array();
  for (const auto& d : devices) {
    doc["devices"].push_back({{"node", d.info.node},
                              {"name", d.info.name},
                              {"port", d.info.port},
                              {"frames", d.frames},
                              {"sum_rel_x", d.sum_rel_x},
                              {"sum_rel_y", d.sum_rel_y},
                              {"duration_s", d.duration_s()},
                              {"rate_hz", d.rate_hz()},
                              {"dropped", d.dropped}});
  }
  std::printf("%s\n", doc.dump(2).c_str());
}

void print_text(const std::string& path, const std::vector<DeviceSummary>& devices) {
  std::printf("%s: %zu device%s\n", path.c_str(), devices.size(), devices.size() == 1 ? "" : "s");
  for (std::size_t i = 0; i < devices.size(); ++i) {
    const auto& d = devices[i];
    std::printf("device %zu: %s\n", i, d.info.name.c_str());
    std::printf("  node      %s\n", d.info.node.empty() ? "-" : d.info.node.c_str());
    std::printf("  port      %s\n", d.info.port.empty() ? "-" : d.info.port.c_str());
    std::printf("  frames    %llu\n", static_cast<unsigned long long>(d.frames));
    std::printf("  sum REL_X %lld\n", static_cast<long long>(d.sum_rel_x));
    std::printf("  sum REL_Y %lld\n", static_cast<long long>(d.sum_rel_y));
    std::printf("  duration  %.3f s\n", d.duration_s());
    std::printf("  rate      %.1f Hz\n", d.rate_hz());
    std::printf("  dropped   %llu\n", static_cast<unsigned long long>(d.dropped));
  }
}

}  // namespace

int run_info(const InfoArgs& args) {
  auto source = open_recording(args.recording);
  if (!source) return report(source.error());
  auto summary = summarize(**source);
  if (!summary) return report(summary.error());
  if (args.json)
    print_json(*summary);
  else
    print_text(args.recording, *summary);
  return std::fflush(stdout) == 0 ? kExitOk : kExitRuntime;
}

}  // namespace odomice::cli
