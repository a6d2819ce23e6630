#!/usr/bin/env bash
# Installs every Debian package mdn needs (idempotent; run as root or with sudo available) and
# the viewer's npm packages, then configures and builds the release preset. Usage: bash scripts/setup.sh [--no-build]
set -euo pipefail
cd "$(dirname "$0")/.."

PKGS=(
  build-essential cmake ninja-build pkg-config git
  libtorch-dev libopenblas0-pthread libgloo-dev libgoogle-glog-dev
  libeigen3-dev libcli11-dev nlohmann-json3-dev libfmt-dev libspdlog-dev
  libzip-dev zipcmp zipmerge ziptool zlib1g-dev
  libcairo2-dev libcgif-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev
  python3-numpy python3-torch python3-dev pybind11-dev python3-pybind11
  python3-venv python3-pip python3-setuptools python3-wheel
  blender
  chromium
)
command -v npm > /dev/null || PKGS+=(nodejs npm)

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi

# The report's 3D viewer: three.js and esbuild (and the browser test's playwright-core and
# pngjs), the versions pinned in viewer/package-lock.json. Without them mdn builds and works,
# and its pages say the viewer was left out.
if ! npm ci --prefix viewer --no-audit --no-fund --loglevel=error; then
  echo "setup: warning: npm could not install viewer/'s packages; the 3D viewer will be left out" >&2
fi

if [ "${1:-}" != "--no-build" ]; then
  cmake --preset release
  cmake --build --preset release
fi
