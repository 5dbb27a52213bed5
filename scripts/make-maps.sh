#!/usr/bin/env bash
# Builds the bundled source objects' affordance maps (8100 views each) and authors their exemplar
# semantic grasps with the `semgrasp author` options listed in each source's exemplars.txt (the
# only way the bundled exemplars are made; `semgrasp demo` reads the same files).
# Usage: scripts/make-maps.sh [OUT_DIR]   (default build/maps; needs a built tree)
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
# Every source object; the exemplars are the lines of its models/objects/NAME/exemplars.txt.
for dir in models/objects/*/; do
  name=$(basename "$dir")
  grep -q '"role": "source"' "$dir/object.json" || continue
  map "$name"
  [ -f "$dir/exemplars.txt" ] || continue
  while read -r label opts; do
    # shellcheck disable=SC2086  # the options are words by design
    author "$name" "$label" $opts
  done < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$dir/exemplars.txt")
done
