#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Command 1 of the README: installs what is missing, builds, starts odomice-gui
# (on the built-in simulated robot when no mice are plugged in). Builds only
# the programs (odomice-gui and the odomice CLI), not the test suite, so a
# fresh machine shows the window in a few minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
ODOMICE_BUILD_TARGETS="odomice-gui odomice" bash scripts/build.sh
exec ./build/app/gui/odomice-gui "$@"
