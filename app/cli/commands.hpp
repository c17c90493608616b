// The odomice subcommands. Each registers its options on the CLI11 app and
// returns a runner; main() calls the runner of the chosen subcommand.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace odomice::cli {

using Runner = std::function<int()>;

Runner add_simulate(CLI::App& app);
Runner add_info(CLI::App& app);
Runner add_track(CLI::App& app);
Runner add_calibrate(CLI::App& app);
Runner add_export(CLI::App& app);
Runner add_devices(CLI::App& app);
Runner add_record(CLI::App& app);
Runner add_udev_rule(CLI::App& app);
Runner add_serve(CLI::App& app);

}  // namespace odomice::cli
