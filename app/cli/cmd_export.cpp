// SPDX-License-Identifier: MIT
// odomice export: a calibration for the robot's own runtime (docs/design.md#command-line):
// a self-contained C header, a plain JSON, or a ROS 2 style YAML file.
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "odomice/atomic_file.hpp"
#include "odomice/calibration_export.hpp"
#include "odomice/calibration_file.hpp"

namespace odomice::cli {
int run_export(const ExportArgs& args) {
  auto format = parse_export_format(args.format);
  if (!format) return report(format.error());
  auto text = read_calibration_text(args.input);  // bounded: kCalibrationMaxFileBytes
  if (!text) return report(text.error());
  auto calibration = parse_calibration(*text, args.input);
  if (!calibration) return report(calibration.error());
  const std::string out = export_calibration(*calibration, *format, *text, args.input);
  if (args.output == "-") {
    std::fwrite(out.data(), 1, out.size(), stdout);
    return std::fflush(stdout) == 0 ? kExitOk : report(Error{Errc::io_error, "stdout: write failed"});
  }
  if (auto s = write_file_atomically(args.output, out); !s) return report(s.error());
  return kExitOk;
}

}  // namespace odomice::cli
