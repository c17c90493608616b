#!/usr/bin/env bash
# Command 2 of the README: installs what is missing, builds, runs every test
# tier except the benchmarks (label bench), then the parsers' and the fault
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
#
# The sanitizer pass is a subset (ODOMICE_CI_ASAN_TESTS, a ctest -R regex;
# ODOMICE_CI_ASAN=0 skips it): everything that reads files a user or a
# hostile party hands us (recordings, calibrations, pose CSV, the fuzz
# reproducers) and the fault tests. The whole unit + device tiers under
# ASan (scripts/test-asan.sh) do not fit CI's 10 minutes on a fresh 2-core
# machine next to the normal build; the times are in README "Continuous
# integration".
#
# Budget guard: from a cold ccache the sanitizer build alone takes minutes
# (it compiles the whole core again); it runs only when the normal part
# finished within ODOMICE_CI_ASAN_AFTER_S (300 s), so that the total stays
# under 10 minutes. A skip is said on stderr, never silent.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
bash scripts/install-deps.sh
bash scripts/build.sh
(cd build && QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j2 -LE bench)

elapsed=$((SECONDS - start))
if [ "${ODOMICE_CI_ASAN:-1}" = 0 ]; then
  echo "test.sh: ASan + UBSan pass skipped (ODOMICE_CI_ASAN=0)" >&2
elif [ "$elapsed" -gt "${ODOMICE_CI_ASAN_AFTER_S:-300}" ]; then
  echo "test.sh: ASan + UBSan pass skipped: the normal tiers took ${elapsed} s (> ${ODOMICE_CI_ASAN_AFTER_S:-300} s," \
       "a cold build?); run scripts/test-asan.sh" >&2
else
  asan_tests=${ODOMICE_CI_ASAN_TESTS:-'^tst_(recording_(read|write|bad_input|streaming)|calibration_file|pose|fuzz_regressions|faults|faults_security)$'}
  bash scripts/test-asan.sh -R "$asan_tests"
fi
