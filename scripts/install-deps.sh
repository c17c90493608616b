#!/usr/bin/env bash
# Installs every Debian 12 package odomice needs to build, run and test.
# Idempotent: packages already present are skipped by apt.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache git
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libgl-dev qt6-websockets-dev
  libqcustomplot-dev
  libeigen3-dev nlohmann-json3-dev libcli11-dev
  libevdev-dev libudev-dev
  libwebsocketpp-dev libasio-dev
  umockdev libumockdev-dev
  libbenchmark-dev libyaml-cpp-dev
  libinput-tools python3-libevdev python3-yaml
  xvfb xauth imagemagick
  desktop-file-utils appstream
)

if [ "$(id -u)" -ne 0 ]; then sudo=sudo; else sudo=; fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The remote-stream tests (tests/remote) drive `odomice serve` with an
# independent Foxglove client under Node.js (tests/remote/node). Debian's
# nodejs/npm unless a node is already installed; `npm ci` only when the
# installed modules do not match the committed lock file.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends nodejs npm
fi
remote_node_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/remote/node"
if ! cmp -s "$remote_node_dir/package-lock.json" "$remote_node_dir/node_modules/.odomice-lock"; then
  (cd "$remote_node_dir" && npm ci --no-audit --no-fund --loglevel=error &&
     cp package-lock.json node_modules/.odomice-lock)
fi

# Node.js runs the interop tests' independent MCAP reader; installed only when
# missing (a NodeSource nodejs already brings npm, and Debian's npm would
# conflict with it). apt-get update first: this may be the first install.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends nodejs npm
fi

# MCAP read-back test (tests/interop/node): @mcap/core pinned by its
# package-lock.json; `npm ci` again only when the lock file changed.
interop_node="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/interop/node"
if [ ! -f "$interop_node/node_modules/.package-lock.json" ] ||
   [ "$interop_node/package-lock.json" -nt "$interop_node/node_modules/.package-lock.json" ]; then
  (cd "$interop_node" && npm ci --no-audit --no-fund --loglevel=error)
fi
