#!/usr/bin/env bash
# Builds the libFuzzer targets (preset "fuzz": Debian's clang, ASan + UBSan, one target per
# reader of outside data, tests/fuzz/) and runs each for SECONDS on a copy of its committed seed
# corpus (tests/fuzz/corpus/TARGET). Exits non-zero on any finding: a crash, a sanitizer
# report, a leak, or an exception that is not a refusal; the input is kept in
# build/fuzz/findings. By hand, run a million executions each: scripts/fuzz.sh --runs 1000000.
# SECONDS and --runs N may be given together; the first limit reached ends the run.
# --jobs J runs J fuzzing processes per target on one shared corpus, each for the whole limit
# (so --runs N --jobs J makes up to N*J executions): a slow reader then uses every core.
# --keep keeps each target's grown corpus in build/fuzz/corpus/TARGET and starts the next --keep
# run from it (with the seeds), so a long campaign can be made of several runs.
# Usage: scripts/fuzz.sh [SECONDS] [--runs N] [--jobs J] [--keep] [TARGET ...]
#        (default 5 s, 1 job, a fresh copy of the seeds, every target)
set -euo pipefail
cd "$(dirname "$0")/.."
limit=()
what=""
jobs=1
keep=0
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) limit+=(-runs="$2"); what="${what:+$what, }a limit of $2 executions"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --keep) keep=1; shift ;;
    [0-9]*) limit+=(-max_total_time="$1"); what="${what:+$what, }$1 s"; shift ;;
    *) break ;;
  esac
done
[ ${#limit[@]} -gt 0 ] || { limit=(-max_total_time=5); what="5 s"; }
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: --jobs needs a whole number above 0, not '$jobs'" >&2; exit 2; }
targets=("$@")
mapfile -t all_targets < <(grep -E '^[a-z0-9_]+$' tests/fuzz/targets.txt)  # the one list, also read by CMake
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
for target in "${targets[@]}"; do
  [[ " ${all_targets[*]} " == *" $target "* ]] ||
    { echo "fuzz.sh: no fuzz target '$target'; there are: ${all_targets[*]}" >&2; exit 2; }
done
build=build/fuzz
cmake --preset fuzz >/dev/null
# Only the fuzz targets (and what they link), not the rest of the tree.
cmake --build --preset fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
# Inputs are written to a tmpfs where there is one: SQLite's syncs and the file writes then cost
# nothing (fuzz_database runs 2.5 times as many inputs as on disk).
# Each target gets a scratch folder of its own there, removed after it.
base=${TMPDIR:-/tmp}
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then base=/dev/shm; fi
# Third-party leaks only, each with its reason in the file.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
# Large shadow regions are cleared with memset, not remapped: the same checks, and the OBJ importer's
# 16 MiB buffer per file (assimp 5.2) then costs 12 % less.
export ASAN_OPTIONS="clear_shadow_mmap_threshold=1099511627776${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
findings=$PWD/$build/findings
mkdir -p "$findings"
status=0
for target in "${targets[@]}"; do
  scratch=$(mktemp -d -p "$base")
  work="$scratch/corpus"
  mkdir "$work"
  cp tests/fuzz/corpus/"$target"/* "$work"/
  kept=$build/corpus/$target
  if [ "$keep" -eq 1 ] && [ -d "$kept" ]; then cp "$kept"/* "$work"/ 2>/dev/null || true; fi
  log=$PWD/$build/fuzz_$target.log
  run=("$build"/tests/fuzz/fuzz_"$target" "${limit[@]}" -timeout=20 -rss_limit_mb=4096
       -artifact_prefix="$findings/$target-" -print_final_stats=1)
  rm -f "$build"/fuzz_"$target".job-*.log
  if [ "$jobs" -gt 1 ]; then
    # libFuzzer writes job K's output to fuzz-K.log in the working folder.
    run=("$PWD/${run[0]}" "${run[@]:1}" -jobs="$jobs" -workers="$jobs")
    ok=0
    (cd "$scratch" && TMPDIR="$scratch" "${run[@]}" "$work" >"$log" 2>&1) || ok=1
    for ((k = 0; k < jobs; ++k)); do
      mv "$scratch/fuzz-$k.log" "$build/fuzz_$target.job-$k.log" 2>/dev/null || true
    done
    logs=("$build"/fuzz_"$target".job-*.log)
  else
    ok=0
    TMPDIR="$scratch" "${run[@]}" "$work" >"$log" 2>&1 || ok=1
    logs=("$log")
  fi
  if [ "$ok" -eq 0 ]; then
    runs=$(cat "${logs[@]}" | grep -a -o 'stat::number_of_executed_units: *[0-9]*' | grep -o '[0-9]*$' |
           awk '{ s += $1 } END { print (NR ? s : "?") }')
    # The run took as long as its slowest job.
    took=$(cat "${logs[@]}" | grep -a -o 'Done [0-9]* runs in [0-9]* second' |
           awk '$5 > m { m = $5 } END { if (NR) print m }' || true)
    echo "fuzz_$target: $runs executions in ${took:-?} s ($what, $jobs job(s)), no finding"
  else
    echo "fuzz_$target: FINDING (log: ${logs[*]}, input: $findings/$target-*)"
    cat "${logs[@]}" | grep -a -E -m 20 "ERROR|SUMMARY|terminate|what\(\)|#[0-9]+ 0x" || tail -20 "${logs[0]}"
    status=1
  fi
  if [ "$keep" -eq 1 ]; then
    rm -rf "$kept.new" && mkdir -p "$kept.new" && cp "$work"/* "$kept.new"/ && rm -rf "$kept" && mv "$kept.new" "$kept"
  fi
  rm -rf "$scratch"
done
exit "$status"
