// SPDX-License-Identifier: MIT
// issue_text.hpp — how calibration issues name things, shared by the checks
// that raise them (solver.cpp, tracking_check.cpp).
#pragma once

#include <cstdio>
#include <string>

#include "odomice/calibration_solver.hpp"

namespace odomice::calib {

inline std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// "mouse 2 (usb-0000:00:14.0-2)": 1-based, then its port (else its node).
inline std::string mouse_name(const CalibrationInput& in, std::size_t i) {
  std::string s = "mouse " + std::to_string(i + 1);
  const DeviceRef& d = in.mice[i];
  if (!d.port.empty()) s += " (" + d.port + ")";
  else if (!d.node.empty()) s += " (" + d.node + ")";
  return s;
}

}  // namespace odomice::calib
