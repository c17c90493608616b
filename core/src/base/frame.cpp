// SPDX-License-Identifier: MIT
#include "odomice/frame.hpp"

namespace odomice {

const char* to_string(FrameKind kind) noexcept {
  switch (kind) {
    case FrameKind::motion: return "motion";
    case FrameKind::device_added: return "device_added";
    case FrameKind::device_removed: return "device_removed";
    case FrameKind::dropped: return "dropped";
  }
  return "unknown";
}

std::string port_from_phys(std::string_view phys) {
  const auto slash = phys.rfind('/');
  if (slash != std::string_view::npos && phys.substr(slash + 1).starts_with("input"))
    phys = phys.substr(0, slash);
  return std::string(phys);
}

std::string port_from_device_group(std::string_view device_group) {
  const auto colon = device_group.find(':');
  if (colon == std::string_view::npos) return {};
  return std::string(device_group.substr(colon + 1));
}

}  // namespace odomice
