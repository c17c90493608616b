#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The unit and device tiers under AddressSanitizer + UndefinedBehaviorSanitizer
# (CMakePresets.json `asan`: Debug at -O1, no GUI, no benchmarks) in
# build-asan/. Any sanitizer report aborts its test. scripts/test.sh (CI)
# runs this after the normal tiers; run it alone after scripts/install-deps.sh.
#
#   scripts/test-asan.sh                      unit + device tiers (CI)
#   scripts/test-asan.sh -L 'unit|cli|device' extra arguments go to ctest
#
# Only the executables of the selected tests are built (their names are
# their targets'), not the CLI tier's: on this 2-core machine every target
# costs CI time. The timings are in docs/development.md#continuous-integration.
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake --preset asan "${launcher[@]}" >/dev/null

# The selected tests (`ctest -N` lists them before anything is built) that
# are also build targets, plus the CLI the fault and device tests start.
mapfile -t tests < <(ctest --preset asan -N "$@" | sed -n 's/^ *Test *#[0-9]*: *//p')
mapfile -t known < <(ninja -C build-asan -t targets all | sed -n 's/^\([A-Za-z0-9_.-]*\): .*/\1/p')
targets=(odomice)
for t in "${tests[@]}"; do
  for k in "${known[@]}"; do
    if [ "$t" = "$k" ]; then targets+=("$t"); break; fi
  done
done
cmake --build --preset asan --target "${targets[@]}"
if [ $# -gt 0 ]; then
  ctest --preset asan "$@"
  exit
fi
ctest --preset asan -L unit
# The device tier serially: umockdev replays each fake mouse on its own
# thread in real time, and two tests at once on 2 cores put a live push's
# reports of different mice into different steps. No retry: the live checks
# compare the live pose with the estimator rerun on the frames actually
# received, and the live idle rule keeps steps open 200 ms for frames the
# replay threads deliver late (odomice/tracker.hpp); a failure is a bug.
ctest --preset asan -L device -j1 --output-on-failure
