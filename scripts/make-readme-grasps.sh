#!/usr/bin/env bash
# Regenerates the grasp pictures of docs/method.md (into resources/readme/; the README's tour shows
# two of them): one stable and one unstable documented `semgrasp grasp` call per bundled object
# class, the bundled exemplars, and two planned grasps of Table 1. Needs a built tree
# (scripts/run-tests.sh or cmake --preset release).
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

# The bundled exemplars, closed on their source objects from the recipes in exemplars.txt, as the
# tool reads them (one NAME LABEL OPTIONS... line each).
while read -r name label opts; do
  echo "== exemplar $name $label: semgrasp grasp --object $name $opts"
  # shellcheck disable=SC2086  # the options are words by design
  "$bin" grasp --object "$name" $opts --image "$out/exemplar_${name}_${label}.png" --size 480x370 | grep -E "^epsilon"
done < <("$bin" objects --role source --recipes)

# Two planned grasps of Table 1 (needs the maps of scripts/make-maps.sh in build/maps).
plan() {  # name map target task yaw
  echo "== plan $1: semgrasp plan --map build/maps/$2.sgmap --target $3 --task $4 --yaw $5"
  "$bin" plan --map "build/maps/$2.sgmap" --target "$3" --task "$4" --yaw "$5" --image "$out/plan_$1.png" | grep -E "^  #1"
}
plan handle_lever gazebo_door_handle handle_lever pull-push 0
plan mug_wide ycb_025_mug mug_wide pour-water 0
