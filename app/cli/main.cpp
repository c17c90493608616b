// SPDX-License-Identifier: MIT
// odomice — command-line front end (docs/design.md#command-line). Thin: parses arguments,
// calls the core, maps errors to exit codes (0 ok, 1 runtime, 2 bad input).
#include <cstdio>
#include <string_view>

#include "commands.hpp"
#include "odomice/log.hpp"

int main(int argc, char** argv) {
  odomice::set_log_handler([](odomice::LogLevel level, std::string_view message) {
    if (level == odomice::LogLevel::debug) return;
    std::fprintf(stderr, "odomice: %s: %.*s\n", odomice::to_string(level),
                 static_cast<int>(message.size()), message.data());
  });
  return odomice::cli::run_command_line(argc, argv);
}
