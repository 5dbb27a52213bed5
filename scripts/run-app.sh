#!/usr/bin/env bash
# The main job: installs the dependencies, builds SemGrasp, makes the bundled source maps with
# their exemplar grasps (once; kept in build/maps and remade when a recipe or object changes), and
# starts the desktop app on the source mug's map with a target mug chosen for planning.
# Extra arguments go to semgrasp-app (e.g. --plan pour-water to plan at once; --help lists them).
# With no display, the window is drawn once under Xvfb and saved to app.png instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)" --target semgrasp semgrasp-app
maps=build/maps
map=$maps/ycb_025_mug.sgmap
if [ ! -f "$map" ] || [ -n "$(find models/objects -newer "$map" \( -name exemplars.txt -o -name object.json \) | head -1)" ]; then
  echo "making the source maps and their exemplars in $maps (about half a minute)"
  SEMGRASP=build/release/app/semgrasp bash scripts/make-maps.sh "$maps"
fi
args=("$map" --target mujoco_mug "$@")
if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  echo "no display: drawing the window once under Xvfb into app.png (with a display, the app opens)"
  exec xvfb-run -a -s "-screen 0 1920x1200x24" build/release/app/semgrasp-app "${args[@]}" --screenshot app.png
fi
exec build/release/app/semgrasp-app "${args[@]}"
