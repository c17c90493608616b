#!/usr/bin/env bash
# The unit, cli and device tiers under AddressSanitizer + UndefinedBehaviorSanitizer
# (CMakePresets.json `asan`: Debug, no GUI, no benchmarks) in build-asan/.
# Any sanitizer report aborts its test. Run after scripts/install-deps.sh.
# Not part of scripts/test.sh (CI's 10-minute budget): from a clean clone
# without ccache this takes 7 m 19 s wall / 6 m 35 s CPU (tst_tracking_accuracy
# alone 80 s in Debug) against 6 m 02 s for scripts/test.sh, measured on the
# shared 2-core machine; about 4 + 4.5 min on idle cores, too close to 10.
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake --preset asan "${launcher[@]}"
cmake --build --preset asan
ctest --preset asan
