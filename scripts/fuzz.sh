#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets (clang, ASan + UBSan; `cmake --preset fuzz`
# into build-fuzz/) and runs each for N seconds (default 60), one after the
# other, starting from the committed seed corpus (tests/fuzz/corpus/) and the
# reproducers (tests/fuzz/regressions/). New corpus entries go to
# build-fuzz/fuzz-corpus/<target>/, crashes to build-fuzz/fuzz-artifacts/.
# A crash stops the script with its reproducer's path: fix the bug, then copy
# the file to tests/fuzz/regressions/<target>/ and list its expected outcome
# in tests/unit/tst_fuzz_regressions.cpp.
#
#   bash scripts/fuzz.sh [SECONDS] [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_libinput_record fuzz_evemu fuzz_calibration fuzz_raw_frames fuzz_remote_message)

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake --preset fuzz "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j2 --target "${targets[@]}"

for t in "${targets[@]}"; do
  work=build-fuzz/fuzz-corpus/$t
  artifacts=build-fuzz/fuzz-artifacts/$t/
  mkdir -p "$work" "$artifacts"
  echo "== $t: ${seconds} s"
  build-fuzz/tests/$t -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts" "$work" "tests/fuzz/corpus/$t" "tests/fuzz/regressions/$t"
done
