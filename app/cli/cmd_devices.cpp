// SPDX-License-Identifier: MIT
// odomice devices: the mice on this computer (docs/design.md#command-line).
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "odomice/device_discovery.hpp"

namespace odomice::cli {
namespace {

std::string hex4(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "%04x", v & 0xffffu);
  return b;
}

}  // namespace

int run_devices(const DevicesArgs& args) {
  const bool json = args.json;
  auto mice = discover_mice();
  if (!mice) return report(mice.error());
  if (json) {
    nlohmann::json doc;
    doc["devices"] = nlohmann::json::array();
    for (const auto& m : *mice) {
      nlohmann::json d{{"node", m.node},         {"name", m.name},          {"port", m.port},
                       {"vendor", hex4(m.vendor)}, {"product", hex4(m.product)}, {"phys", m.phys}};
      d["mouse_dpi"] = m.mouse_dpi ? nlohmann::json(*m.mouse_dpi) : nlohmann::json(nullptr);
      doc["devices"].push_back(std::move(d));
    }
    std::printf("%s\n", doc.dump(2).c_str());
  } else if (mice->empty()) {
    std::fprintf(stderr, "odomice: no mice found (no /dev/input/event* device with REL_X and REL_Y)\n");
  } else {
    for (const auto& m : *mice) {
      std::printf("%-20s %-28s %s:%s  %s", m.node.c_str(), m.port.empty() ? "-" : m.port.c_str(),
                  hex4(m.vendor).c_str(), hex4(m.product).c_str(), m.name.c_str());
      if (m.mouse_dpi) std::printf("  (%d dpi)", *m.mouse_dpi);
      std::printf("\n");
    }
  }
  return std::fflush(stdout) == 0 ? kExitOk : kExitRuntime;
}

}  // namespace odomice::cli
