#!/usr/bin/env bash
# Regenerates the README's grasp pictures: one stable and one unstable documented `semgrasp grasp`
# call per bundled object class. Needs a built tree (scripts/run-tests.sh or cmake --preset release).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${SEMGRASP:-build/release/app/semgrasp}
out=resources/readme
grasp() {  # name object lat,lon roll
  echo "== $1: semgrasp grasp --object $2 --approach $3 --roll $4"
  "$bin" grasp --object "$2" --approach "$3" --roll "$4" --image "$out/grasp_$1.png" --size 560x430 | grep -E "epsilon|contacts:"
}
grasp mug_stable ycb_025_mug 20,180 90
grasp mug_unstable ycb_025_mug 88,0 0
grasp phone_stable phone_handset 30,90 90
grasp phone_unstable phone_handset 60,0 90
grasp handle_stable gazebo_door_handle 0,180 90
grasp handle_unstable gazebo_door_handle 60,0 0
grasp drill_stable ycb_035_power_drill 30,270 90
grasp drill_unstable ycb_035_power_drill 30,90 90
