#!/usr/bin/env bash
# Installs every build, test and run dependency of SemGrasp from Debian 12 packages.
# Run as root (or via sudo). Safe to run again: apt-get skips what is present.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libassimp-dev libfcl-dev libccd-dev libembree-dev libosmesa6-dev
  libqhull-dev libpng-dev libsqlite3-dev liburdfdom-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  qt6-base-dev libqt6opengl6-dev libvtk9-dev
  xvfb xauth
  clang libclang-rt-14-dev  # the fuzz targets: clang and its libFuzzer + sanitizer runtimes (scripts/fuzz.sh)
)
# NOT libvtk9-qt-dev: Debian builds VTK's Qt widget against Qt5, which conflicts with Qt6.

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
