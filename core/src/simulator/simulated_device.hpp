// SPDX-License-Identifier: MIT
// simulated_device.hpp — how a simulated mouse appears as a device.
//
// Empty fields of the mouse's DeviceRef are filled with "sim-N",
// "odomice simulated mouse N" and "/dev/input/sim-N" (N = index + 1), the
// same everywhere (devices(), calibration_of(), the mice file loader) so
// match_devices() pairs them by port.
#pragma once

#include <cstddef>

#include "odomice/frame.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice::sim {

DeviceRef device_ref_for(const MouseModel& mouse, std::size_t index);
DeviceInfo device_info_for(const MouseModel& mouse, std::size_t index);

}  // namespace odomice::sim
