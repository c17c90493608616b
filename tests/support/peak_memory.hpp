// SPDX-License-Identifier: MIT
// peak_memory.hpp — the process's resident memory from /proc/self, for the
// tests that bound how much a long read or run grows it (tests/support is
// on every Qt test's include path). Linux only, like the tests using it.
#pragma once

#include <fstream>
#include <string>

namespace odomice::test {

// A kB field of /proc/self/status ("VmHWM:     12345 kB" for "VmHWM");
// -1 when the field is missing.
inline long proc_status_kib(const char* field) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::string key = std::string(field) + ":";
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size()));
  return -1;
}

// Peak resident memory so far (VmHWM), in KiB.
inline long peak_rss_kib() { return proc_status_kib("VmHWM"); }

// Resets VmHWM to the current RSS (Linux >= 4.0), so that a test measures
// the peak of its own work only; false if not permitted.
inline bool reset_peak_rss() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.flush();
  return bool(f);
}

}  // namespace odomice::test
