#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Configures and builds odomice into build/ (Ninja, -j2, ccache when present).
# Extra arguments go to the CMake configure step; ODOMICE_BUILD_TARGETS
# (space-separated) builds only those targets (command 1 builds just the
# programs, not the test suite); ODOMICE_CONFIGURE_ONLY=1 only configures.
#
# RelWithDebInfo at -g1: line tables and function names (backtraces, perf,
# callgrind) without full debug info, which cost a quarter of every compile
# and most of every link on 2 cores (tst_estimator_fit.cpp: 37.7 s of CPU at
# -g, 29.4 s at -g1). Pass -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g -DNDEBUG"
# for a debugger session with locals.
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  "${launcher[@]}" "$@"
[ "${ODOMICE_CONFIGURE_ONLY:-0}" = 1 ] && exit 0
targets=()
if [ -n "${ODOMICE_BUILD_TARGETS:-}" ]; then
  read -r -a names <<<"$ODOMICE_BUILD_TARGETS"
  targets=(--target "${names[@]}")
fi
cmake --build build -j2 "${targets[@]}"
