#!/usr/bin/env bash
# The unit, cli and device tiers under AddressSanitizer + UndefinedBehaviorSanitizer
# (CMakePresets.json `asan`: Debug, no GUI, no benchmarks) in build-asan/.
# Any sanitizer report aborts its test. Run after scripts/install-deps.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake --preset asan "${launcher[@]}"
cmake --build --preset asan
ctest --preset asan
