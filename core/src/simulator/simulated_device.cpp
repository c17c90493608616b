// SPDX-License-Identifier: MIT
#include "simulated_device.hpp"

#include <cmath>
#include <string>

namespace odomice::sim {

DeviceRef device_ref_for(const MouseModel& mouse, std::size_t index) {
  const std::string n = std::to_string(index + 1);
  DeviceRef ref = mouse.device;
  if (ref.port.empty()) ref.port = "sim-" + n;
  if (ref.name.empty()) ref.name = "odomice simulated mouse " + n;
  if (ref.node.empty()) ref.node = "/dev/input/sim-" + n;
  return ref;
}

DeviceInfo device_info_for(const MouseModel& mouse, std::size_t index) {
  const DeviceRef ref = device_ref_for(mouse, index);
  DeviceInfo info;
  info.node = ref.node;
  info.name = ref.name;
  info.port = ref.port;
  info.phys = ref.port + "/input0";
  info.bustype = 0x06;  // BUS_VIRTUAL
  // What udev's MOUSE_DPI would say: the mean resolution in counts per inch.
  info.mouse_dpi = static_cast<int>(
      std::lround(0.5 * (mouse.counts_per_m.x + mouse.counts_per_m.y) * 0.0254));
  return info;
}

}  // namespace odomice::sim
