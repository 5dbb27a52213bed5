#!/usr/bin/env bash
# Installs the dependencies, builds SemGrasp (release preset, warnings as errors) and runs every
# test suite with CTest, then smoke-runs the fuzz targets. The one command CI runs (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
# Image-producing tests write into build/release/test-output (kept by CI on failure).
# One X server (Xvfb) for the whole run: the GUI tests with a 3-D view need a real GL platform.
xvfb-run -a -s "-screen 0 1920x1200x24" ctest --preset release -j 2 --timeout 900
# Every reader of outside data, fuzzed briefly (a smoke run; see scripts/fuzz.sh for long runs).
bash scripts/fuzz.sh 3
