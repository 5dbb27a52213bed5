#!/usr/bin/env bash
# Rebuilds the generated bundled objects (models/objects/<name>/ for the procedural mugs,
# handsets, handles and drills) with `semgrasp make-objects`. Real (copied) objects are not
# touched. The output is deterministic: commit what this writes, never hand-edit it.
#
# usage: scripts/make-objects.sh [BUILD_DIR] [make-objects options, e.g. --only mug_wide]
#   BUILD_DIR defaults to build/release (as made by `cmake --preset release`); it is configured
#   with that preset if missing, and the semgrasp tool is (re)built in it first.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/release"
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then
  build="$(cd "$1" 2>/dev/null && pwd || echo "$1")"
  shift
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  if [ "$build" = "$root/build/release" ]; then
    (cd "$root" && cmake --preset release)
  else
    echo "make-objects: $build is not a configured build directory" >&2
    exit 2
  fi
fi
cmake --build "$build" --target semgrasp
tool="$build/app/semgrasp"
[ -x "$tool" ] || { echo "make-objects: $tool was not built" >&2; exit 1; }
# Explicit --out: the source tree's models, whatever SEMGRASP_MODELS says.
exec "$tool" make-objects --out "$root/models/objects" "$@"
