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
# Every source object, asked of the tool (nothing here reads object.json or exemplars.txt); its
# exemplars are the recipes of its models/objects/NAME/exemplars.txt, authored by the tool's own
# parser of that file.
sources=$("$bin" objects --role source --names)
for name in $sources; do
  map "$name"
  recipes=models/objects/$name/exemplars.txt
  [ -f "$recipes" ] || continue
  "$bin" author --map "$out/$name.sgmap" --recipes "$recipes" | grep -E "^==|^epsilon|^task|^authored|now holds"
done
