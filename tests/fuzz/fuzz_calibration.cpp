// SPDX-License-Identifier: MIT
// fuzz_calibration.cpp — libFuzzer entry point; the work is in fuzz_harness.cpp.
#include <cstddef>
#include <cstdint>

#include "fuzz_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)odomice::fuzz::run_calibration(data, size);
  return 0;
}
