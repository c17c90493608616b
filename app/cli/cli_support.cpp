// SPDX-License-Identifier: MIT
#include "cli_support.hpp"

namespace odomice::cli {

OutputFile::OutputFile(const std::string& path) {
  if (path.empty() || path == "-") {
    file_ = stdout;
  } else {
    file_ = std::fopen(path.c_str(), "w");
    owned_ = true;
  }
}

OutputFile::~OutputFile() { close(); }

bool OutputFile::close() {
  if (!file_) return true;
  bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  if (owned_) ok = (std::fclose(file_) == 0) && ok;
  file_ = nullptr;
  return ok;
}

}  // namespace odomice::cli
