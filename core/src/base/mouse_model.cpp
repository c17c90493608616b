#include "odomice/mouse_model.hpp"

#include <cmath>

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

Result<std::vector<int>> match_devices(const Calibration& calibration,
                                       const std::vector<DeviceInfo>& devices) {
  const auto& mice = calibration.mice;
  std::vector<int> device_to_mouse(devices.size(), -1);
  std::vector<bool> mouse_taken(mice.size(), false);

  auto match_by = [&](auto&& same) {
    for (std::size_t d = 0; d < devices.size(); ++d) {
      if (device_to_mouse[d] >= 0) continue;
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

  for (std::size_t d = 0; d < devices.size(); ++d) {
    if (device_to_mouse[d] >= 0) continue;
    const auto& dev = devices[d];
    std::string what = "device " + std::to_string(d) + " '" + dev.name + "'";
    if (!dev.port.empty()) what += " on port " + dev.port;
    else if (!dev.node.empty()) what += " at " + dev.node;
    return Error{Errc::device_mismatch,
                 what + " matches no mouse of the calibration (matched by port, node, then order)"};
  }
  return device_to_mouse;
}

}  // namespace odomice
