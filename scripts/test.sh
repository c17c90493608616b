#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Command 2 of the README: installs what is missing, builds, runs the whole
# test suite except the benchmarks (label bench, docs/performance.md).
#
# Two builds, each tier in one of them:
#  - build-asan/ (CMakePresets.json `asan`: AddressSanitizer + UBSan, -O1):
#    the unit and device tiers, so every parser, the estimator, calibration,
#    the fault tests and the live-mice code (reader thread, record, live
#    track, serve, the Odometer runtime, against umockdev's fake mice) run
#    under the sanitizers;
#  - build/ (scripts/build.sh, RelWithDebInfo): the programs and the other
#    tiers (cli, gui, packaging: the CLI end to end, the GUI, the installed
#    package).
# Each build compiles only what its tiers run (a cold CI machine has 2 cores;
# times in docs/development.md#continuous-integration). ODOMICE_CI_ASAN=0 runs the unit
# and device tiers in build/ instead (no sanitizers).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
bash scripts/install-deps.sh

if [ "${ODOMICE_CI_ASAN:-1}" = 0 ]; then
  normal=(-LE bench)
  first=(-LE 'bench|device')
else
  normal=(-LE 'bench|unit|device')
  first=(-LE 'bench|unit|device')
fi
# Configure, then build the programs and the tests the normal tiers run in
# one go (one ninja run keeps both cores busy to the end).
ODOMICE_CONFIGURE_ONLY=1 bash scripts/build.sh -DODOMICE_BUILD_BENCHMARKS=OFF
mapfile -t tests < <(cd build && ctest -N "${normal[@]}" | sed -n 's/^ *Test *#[0-9]*: *//p')
mapfile -t known < <(ninja -C build -t targets all | sed -n 's/^\([A-Za-z0-9_.-]*\): .*/\1/p')
targets=(odomice odomice-gui)
for t in "${tests[@]}"; do
  for k in "${known[@]}"; do
    if [ "$t" = "$k" ]; then targets+=("$t"); break; fi
  done
done
cmake --build build -j2 --target "${targets[@]}"
(cd build && QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j2 "${first[@]}")
echo "test.sh: install, build and the ${normal[*]} tiers took $((SECONDS - start)) s" >&2

if [ "${ODOMICE_CI_ASAN:-1}" = 0 ]; then
  # Serially, without a retry: see scripts/test-asan.sh.
  (cd build && QT_QPA_PLATFORM=offscreen ctest --output-on-failure -L device)
else
  bash scripts/test-asan.sh
  echo "test.sh: total with the ASan + UBSan unit and device tiers $((SECONDS - start)) s" >&2
fi
