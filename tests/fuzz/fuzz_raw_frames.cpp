// SPDX-License-Identifier: MIT
// fuzz_raw_frames.cpp — libFuzzer entry point for the /odomice/frames
// decoder (odomice/foxglove_decode.hpp); the work is in fuzz_harness_raw_frames.cpp.
#include <cstddef>
#include <cstdint>

#include "fuzz_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)odomice::fuzz::run_raw_frames(data, size);
  return 0;
}
