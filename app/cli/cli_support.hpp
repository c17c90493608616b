// SPDX-License-Identifier: MIT
// Helpers shared by the odomice subcommands: exit codes and error reporting.
// Errors go to stderr as one line "odomice: <message>" (docs/design.md#command-line).
#pragma once

#include <cstdio>
#include <string>

#include "odomice/error.hpp"

namespace odomice::cli {

enum ExitCode : int { kExitOk = 0, kExitRuntime = 1, kExitBadInput = 2 };

inline int report(const Error& error) {
  std::fprintf(stderr, "odomice: %s\n", error.message.c_str());
  return is_bad_input(error.code) ? kExitBadInput : kExitRuntime;
}

inline int usage_error(const std::string& message) {
  std::fprintf(stderr, "odomice: %s\n", message.c_str());
  return kExitBadInput;
}

// An output FILE* that is stdout for "-" or an empty path.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  std::FILE* get() const { return file_; }
  bool ok() const { return file_ != nullptr; }
  // Flushes and closes; false (with errno set) when data could not be written.
  bool close();

 private:
  std::FILE* file_ = nullptr;
  bool owned_ = false;
};

}  // namespace odomice::cli
