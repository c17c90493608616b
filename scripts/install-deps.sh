#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every Debian 12 package odomice needs to build, run and test.
# Idempotent: packages already present are skipped by apt.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache git
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libgl-dev qt6-websockets-dev
  libqcustomplot-dev
  libeigen3-dev nlohmann-json3-dev libcli11-dev libzstd-dev
  libevdev-dev libudev-dev
  libwebsocketpp-dev libasio-dev
  umockdev libumockdev-dev
  libbenchmark-dev libyaml-cpp-dev
  libinput-tools python3-libevdev python3-yaml
  xvfb xauth imagemagick
  desktop-file-utils appstream
  man-db  # tests/packaging: `man -l` renders the man pages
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

# Node.js for the tests' independent clients: tests/remote/node
# (@foxglove/ws-protocol, drives `odomice serve`) and tests/interop/node
# (@mcap/core, reads the MCAP export back). Debian's nodejs/npm only when
# missing (a NodeSource nodejs already brings npm, and Debian's npm would
# conflict with it). apt-get update first: this may be the first install.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends nodejs npm
fi

# `npm ci` in DIR (modules pinned by its committed package-lock.json) only
# when the installed modules do not match that lock file: the stamp is a
# copy of the lock file in node_modules, written after a successful install.
npm_ci_if_changed() {
  local dir="$1"
  if ! cmp -s "$dir/package-lock.json" "$dir/node_modules/.odomice-lock"; then
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error &&
       cp package-lock.json node_modules/.odomice-lock)
  fi
}
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
npm_ci_if_changed "$root/tests/remote/node"
npm_ci_if_changed "$root/tests/interop/node"
