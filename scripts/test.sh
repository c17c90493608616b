#!/usr/bin/env bash
# Command 2 of the README: installs what is missing, builds, runs every test
# tier except the benchmarks (label bench).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd build
QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j2 -LE bench
