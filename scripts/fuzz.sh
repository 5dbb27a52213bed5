#!/usr/bin/env bash
# Builds the libFuzzer targets (preset "fuzz": Debian's clang, ASan + UBSan, one target per
# reader of outside data, tests/fuzz/) and runs each for SECONDS on a copy of its committed seed
# corpus (tests/fuzz/corpus/TARGET). Exits non-zero on any finding: a crash, a sanitizer
# report, a leak, or an exception that is not a refusal; the input is kept in
# build/fuzz/findings. By hand, run longer (e.g. 600) for a million or more executions each.
# Usage: scripts/fuzz.sh [SECONDS]   (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-5}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"
# Third-party leaks only, each with its reason in the file.
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
findings=build/fuzz/findings
mkdir -p "$findings"
status=0
for target in map object_json hand contacts grasp_json recipes mesh database; do
  work=$(mktemp -d)
  cp tests/fuzz/corpus/"$target"/* "$work"/
  log=build/fuzz/fuzz_$target.log
  # Full allocation stacks where a suppression must see past a library built without frame
  # pointers (assimp, urdfdom; tests/fuzz/lsan.supp).
  unwind=1
  case "$target" in mesh | hand) unwind=0 ;; esac
  if ASAN_OPTIONS="fast_unwind_on_malloc=$unwind" build/fuzz/tests/fuzz/fuzz_"$target" -max_total_time="$secs" -timeout=20 -rss_limit_mb=4096 \
       -artifact_prefix="$findings/$target-" -print_final_stats=1 "$work" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz_$target: $runs executions in ${secs} s, no finding"
  else
    echo "fuzz_$target: FINDING (log: $log, input: $findings/$target-*)"
    grep -E -m 20 "ERROR|SUMMARY|terminate|what\(\)|#[0-9]+ 0x" "$log" || tail -20 "$log"
    status=1
  fi
  rm -rf "$work"
done
exit "$status"
