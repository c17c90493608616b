// SPDX-License-Identifier: MIT
// odomice udev-rule: print a udev rule that hides the calibrated mice from the
// desktop (docs/design.md#command-line; the text and its reasons: odomice/udev_rule.hpp).
#include <cstdio>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "odomice/atomic_file.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/udev_rule.hpp"

namespace odomice::cli {
int run_udev_rule(const UdevRuleArgs& args) {
  auto calibration = load_calibration(args.calibration);
  if (!calibration) return report(calibration.error());
  auto rule = udev_hide_rule(*calibration, args.calibration);
  if (!rule) return report(rule.error());
  if (args.output.empty() || args.output == "-") {
    std::fwrite(rule->data(), 1, rule->size(), stdout);
    return std::fflush(stdout) == 0 ? kExitOk : report(Error{Errc::io_error, "stdout: write failed"});
  }
  if (Status st = write_file_atomically(args.output, *rule); !st) return report(st.error());
  return kExitOk;
}

}  // namespace odomice::cli
