#!/usr/bin/env bash
# Command 1 of the README: installs what is missing, builds, starts odomice-gui
# (on the built-in simulated robot when no mice are plugged in).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
exec ./build/app/gui/odomice-gui "$@"
