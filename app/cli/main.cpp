// odomice — command-line front end (DESIGN.md §6). Thin: parses arguments,
// calls the core, maps errors to exit codes (0 ok, 1 runtime, 2 bad input).
#include <cstdio>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "odomice/log.hpp"

int main(int argc, char** argv) {
  using namespace odomice::cli;
  odomice::set_log_handler([](odomice::LogLevel level, std::string_view message) {
    if (level == odomice::LogLevel::debug) return;
    std::fprintf(stderr, "odomice: %s: %.*s\n", odomice::to_string(level),
                 static_cast<int>(message.size()), message.data());
  });

  CLI::App app{"odomice: dead-reckoning odometry from several optical mice"};
  app.require_subcommand(1);
  const std::map<std::string, Runner> runners{
      {"simulate", add_simulate(app)},
      {"info", add_info(app)},
      {"track", add_track(app)},
      {"calibrate", add_calibrate(app)},
      {"export", add_export(app)},
      {"devices", add_devices(app)},
      {"record", add_record(app)},
      {"udev-rule", add_udev_rule(app)},
      {"serve", add_serve(app)},
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    return usage_error(e.what() + std::string(" (see odomice --help)"));
  }
  for (const auto* sub : app.get_subcommands()) {
    auto it = runners.find(sub->get_name());
    if (it != runners.end()) return it->second();
  }
  return usage_error("no subcommand given");
}
