#!/usr/bin/env bash
# Retakes the pictures of the app shown in docs/app.md (one of them also on the README's front
# page): runs the GUI test that drives the main window through each main view
# (tests/gui/test_readme_shots.cpp) under Xvfb and copies what it saved into resources/readme/.
# Usage: scripts/update-readme-shots.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
xvfb-run -a -s "-screen 0 1920x1200x24" "$build/tests/semgrasp_gui_tests" --gtest_filter='ReadmeShots.*'
cp -v "$build"/test-output/readme/app_*.png resources/readme/
