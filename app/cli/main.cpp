// odomice — command-line front end (DESIGN.md §6). Thin: parses arguments,
// calls the core, maps errors to exit codes (0 ok, 1 runtime, 2 bad input).
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"odomice: dead-reckoning odometry from several optical mice"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
