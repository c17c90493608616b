// SPDX-License-Identifier: MIT
#include "odomice/mouse_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "odomice/log.hpp"

namespace odomice {

Vec2 MouseModel::displacement_m(double dx_counts, double dy_counts) const noexcept {
  // Mirror of evdev axes into (forward, left), then the mount rotation.
  const double fwd = -dy_counts / counts_per_m.y;
  const double left = -dx_counts / counts_per_m.x;
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  return Vec2{c * fwd - s * left, s * fwd + c * left};
}

Vec2 MouseModel::counts_for(const Vec2& d) const noexcept {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  const double fwd = c * d.x + s * d.y;
  const double left = -s * d.x + c * d.y;
  return Vec2{-left * counts_per_m.x, -fwd * counts_per_m.y};
}

namespace {

std::string describe_device(std::size_t index, const DeviceInfo& dev) {
  std::string what = "device " + std::to_string(index) + " '" + dev.name + "'";
  if (!dev.port.empty()) what += " on port " + dev.port;
  else if (!dev.node.empty()) what += " at " + dev.node;
  return what;
}

}  // namespace

Result<std::vector<int>> match_devices(const Calibration& calibration,
                                       const std::vector<DeviceInfo>& devices) {
  const auto& mice = calibration.mice;
  std::vector<int> device_to_mouse(devices.size(), -1);
  std::vector<bool> mouse_taken(mice.size(), false);
  // A device that declares no REL_X/REL_Y (a keyboard recorded beside the
  // mice) is never a candidate, not even by order.
  auto candidate = [&](std::size_t d) { return devices[d].reports_rel_xy.value_or(true); };

  auto match_by = [&](auto&& same) {
    for (std::size_t d = 0; d < devices.size(); ++d) {
      if (device_to_mouse[d] >= 0 || !candidate(d)) continue;
      for (std::size_t m = 0; m < mice.size(); ++m) {
        if (mouse_taken[m] || !same(devices[d], mice[m].device)) continue;
        device_to_mouse[d] = static_cast<int>(m);
        mouse_taken[m] = true;
        break;
      }
    }
  };
  match_by([](const DeviceInfo& dev, const DeviceRef& ref) {
    return !ref.port.empty() && dev.port == ref.port;
  });
  match_by([](const DeviceInfo& dev, const DeviceRef& ref) {
    return !ref.node.empty() && dev.node == ref.node;
  });
  // By order, only where a port comparison was impossible.
  match_by([](const DeviceInfo& dev, const DeviceRef& ref) {
    return dev.port.empty() || ref.port.empty();
  });

  std::size_t matched = 0;
  std::string unmatched;  // the mice left out, for the error below
  for (std::size_t d = 0; d < devices.size(); ++d) {
    if (device_to_mouse[d] >= 0) {
      ++matched;
    } else if (candidate(d)) {
      const std::string what = describe_device(d, devices[d]);
      unmatched += (unmatched.empty() ? "" : "; ") + what;
      log_warning(what + " matches no mouse of the calibration (matched by port, node, then order); left out");
    }
  }
  // Two mice are the fewest that measure a rotation; a calibration of one
  // mouse needs that one.
  const std::size_t needed = std::min<std::size_t>(2, mice.size());
  if (matched < needed)
    return Error{Errc::device_mismatch,
                 std::to_string(matched) + " of the source's devices match a mouse of the calibration (need " +
                     std::to_string(needed) + ")" + (unmatched.empty() ? "" : ": " + unmatched + " match none")};
  for (std::size_t m = 0; m < mice.size(); ++m) {
    if (mouse_taken[m]) continue;
    const DeviceRef& ref = mice[m].device;
    std::string what = "calibrated mouse " + std::to_string(m + 1);
    if (!ref.name.empty()) what += " '" + ref.name + "'";
    if (!ref.port.empty()) what += " (port " + ref.port + ")";
    log_warning(what + " is not in the source; tracking without it");
  }
  return device_to_mouse;
}

}  // namespace odomice
