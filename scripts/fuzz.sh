#!/usr/bin/env bash
# Builds the libFuzzer targets (preset "fuzz": Debian's clang, ASan + UBSan, one target per
# reader of outside data, tests/fuzz/) and runs each for SECONDS on a copy of its committed seed
# corpus (tests/fuzz/corpus/TARGET). Exits non-zero on any finding: a crash, a sanitizer
# report, a leak, or an exception that is not a refusal; the input is kept in
# build/fuzz/findings. By hand, run a million executions each: scripts/fuzz.sh --runs 1000000.
# Usage: scripts/fuzz.sh [SECONDS | --runs N] [TARGET ...]   (default 5 s, every target)
set -euo pipefail
cd "$(dirname "$0")/.."
limit=(-max_total_time="${1:-5}")
what="${1:-5} s"
if [ "${1:-}" = "--runs" ]; then
  limit=(-runs="$2")
  what="a limit of $2 executions"
  shift 2
elif [ $# -gt 0 ]; then
  shift
fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(map object_json hand contacts grasp_json recipes mesh database)
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"
# Inputs are written to a tmpfs where there is one: SQLite's syncs and the file writes then cost
# nothing (fuzz_database runs 2.5 times as many inputs as on disk).
# Each target gets a scratch folder of its own there, removed after it.
base=${TMPDIR:-/tmp}
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then base=/dev/shm; fi
# Third-party leaks only, each with its reason in the file.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
findings=build/fuzz/findings
mkdir -p "$findings"
status=0
for target in "${targets[@]}"; do
  scratch=$(mktemp -d -p "$base")
  work="$scratch/corpus"
  mkdir "$work"
  cp tests/fuzz/corpus/"$target"/* "$work"/
  log=build/fuzz/fuzz_$target.log
  if TMPDIR="$scratch" build/fuzz/tests/fuzz/fuzz_"$target" "${limit[@]}" -timeout=20 -rss_limit_mb=4096 \
       -artifact_prefix="$findings/$target-" -print_final_stats=1 "$work" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    took=$(grep -o 'in [0-9]* second' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
    echo "fuzz_$target: $runs executions in $took s ($what), no finding"
  else
    echo "fuzz_$target: FINDING (log: $log, input: $findings/$target-*)"
    grep -E -m 20 "ERROR|SUMMARY|terminate|what\(\)|#[0-9]+ 0x" "$log" || tail -20 "$log"
    status=1
  fi
  rm -rf "$scratch"
done
exit "$status"
