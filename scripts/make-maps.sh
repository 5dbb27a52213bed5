#!/usr/bin/env bash
# Builds the bundled source objects' affordance maps (8100 views each) and authors their exemplar
# semantic grasps with documented `semgrasp author` calls: the only way the bundled exemplars are
# made. Usage: scripts/make-maps.sh [OUT_DIR]   (default build/maps; needs a built tree)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${SEMGRASP:-build/release/app/semgrasp}
out=${1:-build/maps}
mkdir -p "$out"
map() { "$bin" build-map "$1" -o "$out/$1.sgmap" | tail -1; }
author() {  # map label grasp options...
  local m=$1 label=$2
  shift 2
  echo "== $m: semgrasp author --label $label $*"
  "$bin" author --map "$out/$m.sgmap" --label "$label" "$@" | grep -E "^epsilon|^task|^authored"
}
map ycb_025_mug
author ycb_025_mug pour-water --approach 5,270 --roll 90            # a side wrap below the rim
map ycb_035_power_drill
author ycb_035_power_drill hold-and-drill --approach 10,270 --roll 90 --aim -0.027,-0.002,0.08  # around the grip
map phone_handset
author phone_handset answer-call --approach 88,0 --roll 90 --aim -0.002,0,0.018 --flex 1.0  # a pinch on the grip from above
map gazebo_door_handle
# Not yet found (see the README): pull-push and push-sideways on the door handle, whose lever
# stands only 44 mm off the door.
