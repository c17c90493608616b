// SPDX-License-Identifier: MIT
// odomice/atomic_file.hpp — replace a file without ever leaving half of it.
//
// A calibration, an export or a udev rule is written to a temporary file in
// the same folder, fsync'ed and renamed over the target: a crash or a full
// disk leaves the old file whole (or no file), never a truncated one.
#pragma once

#include <string>

#include "odomice/error.hpp"

namespace odomice {

// Writes `contents` to `path` atomically (temp file + fsync + rename).
// Errors name the path and the failing step.
Status write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace odomice
