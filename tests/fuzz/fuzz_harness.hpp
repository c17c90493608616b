// SPDX-License-Identifier: MIT
// fuzz_harness.hpp — what each fuzz target does with one input, shared by
// the libFuzzer binaries (tests/fuzz/fuzz_*.cpp) and the unit test that
// replays their crash reproducers (tests/unit/tst_fuzz_regressions.cpp).
//
// Inputs go through the public API only: the recording readers take a path,
// so the bytes are written to a file in a private temporary directory; the
// calibration loader has an in-memory entry point (parse_calibration).
//
// Beyond "no crash, no sanitizer report", each harness checks the contracts
// every caller relies on and aborts (a finding) when one breaks:
//  - recordings: every frame names a listed device, per-device time never
//    goes backwards, a failed read() keeps failing, an error message is one
//    line naming the file;
//  - calibrations: an accepted file holds only finite values within the
//    documented limits, and serialize → parse gives the same calibration;
//  - RawFrames messages (odomice/foxglove_decode.hpp; fuzz_harness_raw_frames.cpp):
//    an accepted message is within the limits, its frames name listed
//    devices, and encode → decode gives it back (the same bytes again); an
//    error is one line of at most 200 printable ASCII characters.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace odomice::fuzz {

struct Outcome {
  bool accepted = false;     // opened / parsed without error
  std::size_t frames = 0;    // frames read (recordings)
  std::string error;         // the error message when not accepted (or a read error)
};

// The harnesses abort() with a message on stderr when a contract breaks.
Outcome run_libinput_record(const std::uint8_t* data, std::size_t size);
Outcome run_evemu(const std::uint8_t* data, std::size_t size);
Outcome run_calibration(const std::uint8_t* data, std::size_t size);
Outcome run_raw_frames(const std::uint8_t* data, std::size_t size);  // frames = decoded frames

}  // namespace odomice::fuzz
