#!/usr/bin/env bash
# Installs the dependencies, builds SemGrasp and runs the headless demo: maps of the bundled
# source objects (cached in ~/.cache/semgrasp/maps) and approach-direction accuracy on every
# bundled target. Extra arguments go to `semgrasp demo` (e.g. --trials 0 for all 8100 views).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)" --target semgrasp
exec ./build/release/app/semgrasp demo "$@"
