#!/usr/bin/env bash
# LeakSanitizer's tracer crash at exit ("Tracer caught signal 11 ... LeakSanitizer has encountered
# a fatal error"; issue 24, docs/reliability.md), reproduced two ways.
#
#   bash scripts/lsan-tracer-repro.sh [RUNS]
#       The smallest program that shows it (tests/sanitizer/dtls_exit.c): built with the C compiler
#       ($CC, else gcc) and -fsanitize=address, run RUNS times (default 5) with the asan test
#       preset's ASAN_OPTIONS minus the workaround, then RUNS times with the preset's own. Prints
#       the crashes of each. Exits 1 if the preset's options still crash. If the program does not
#       crash without the workaround either, the runtime has been fixed (LLVM b1bd52cd) and it says
#       the workaround can go.
#   bash scripts/lsan-tracer-repro.sh --check
#       What CTest runs in the asan build (LsanTracer.DynamicTlsAtExit): the program 3 times with
#       the ASAN_OPTIONS it was given (the preset's), none may crash; and once without the
#       workaround, to report whether the runtime still has the bug.
#   bash scripts/lsan-tracer-repro.sh --gui RUNS TEST [off|on]
#       The old crash in the real process: the GUI test binary of build/asan (or $BUILD) runs one
#       TEST RUNS times, two at a time (each under its own Xvfb) beside HOGS CPU hogs (default 2),
#       with the preset's options (on, the default) or without the workaround (off). Counts the
#       tracer crashes and the runs in which LeakSanitizer scanned a misread TLS block
#       (log_threads=1), prints the range and the crash of each, and where each run's heap TLS
#       blocks began modulo 4096 (ASan verbosity=2). Needs the asan build.
#   bash scripts/lsan-tracer-repro.sh --steer RUNS TEST [off|on]
#       The old crash in the real process every time: as --gui, one copy at a time and no hogs, with
#       tests/sanitizer/steer_llvm_tls.c preloaded, which puts the main thread's libLLVM-15 TLS
#       block at 16 mod 4096 (where about one run in 256 puts it by chance). off: the tracer crashes
#       after "[  PASSED  ] 1 test." in every run; on (the preset's options): no run crashes.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

preset_asan_options() {
  python3 - "$root/CMakePresets.json" <<'PY'
import json, sys
presets = json.load(open(sys.argv[1]))["testPresets"]
print(next(p for p in presets if p["name"] == "asan")["environment"]["ASAN_OPTIONS"])
PY
}
without_workaround() { echo "$1" | tr ':' '\n' | grep -v '^intercept_tls_get_addr=' | paste -sd: -; }

build_program() {
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  local cc=${CC:-gcc}
  "$cc" -O1 -g -fPIC -shared tests/sanitizer/dtls_module.c -o "$work/libdtls_module.so"
  "$cc" -O1 -g -fsanitize=address tests/sanitizer/dtls_exit.c -o "$work/dtls_exit" -ldl -lpthread
}

# run_program OPTIONS RUNS: prints how many of RUNS exits crashed in the tracer.
run_program() {
  local crashes=0 i
  for ((i = 0; i < $2; ++i)); do
    if ASAN_OPTIONS=$1 "$work/dtls_exit" 64 "$work/libdtls_module.so" >"$work/out" 2>&1; then :; fi
    if grep -q 'Tracer caught signal' "$work/out"; then crashes=$((crashes + 1)); fi
  done
  echo "$crashes"
}

# --gui and --steer: RUNS TEST [on|off] into runs, test, mode, bin and options (the preset's
# ASAN_OPTIONS, without the workaround for "off").
gui_args() {
  runs=${2:?runs}
  test=${3:?test name}
  mode=${4:-on}
  bin=${BUILD:-$root/build/asan}/tests/semgrasp_gui_tests
  [[ -x $bin ]] || { echo "no $bin: build the asan preset first"; exit 2; }
  options=$(preset_asan_options)
  if [[ $mode == off ]]; then options=$(without_workaround "$options"); fi
}

case "${1:-}" in
  --check)
    build_program
    with=${ASAN_OPTIONS:-$(preset_asan_options)}
    if ! echo "$with" | grep -q 'intercept_tls_get_addr=0'; then
      echo "ASAN_OPTIONS ($with) lacks intercept_tls_get_addr=0, the workaround of issue 24"
      exit 1
    fi
    crashes=$(run_program "$with" 3)
    echo "with ASAN_OPTIONS=$with: $crashes of 3 exits crashed in LeakSanitizer's tracer"
    bare=$(run_program "$(without_workaround "$with")" 1)
    if [[ $bare == 0 ]]; then
      echo "without intercept_tls_get_addr=0 it does not crash either: this runtime has the fix;" \
           "the workaround in CMakePresets.json can go"
    else
      echo "without intercept_tls_get_addr=0 it still crashes: the runtime has the bug (workaround needed)"
    fi
    [[ $crashes == 0 ]]
    ;;
  --gui)
    gui_args "$@"
    out=$(mktemp -d)
    echo "$runs runs of $test, ASAN_OPTIONS=$options, logs in $out"
    # verbosity=2: the runtime logs every dynamic TLS block it records ("tls_beg: ..."), and
    # "glibc >=2.19 suspected" for each one it misreads.
    export ASAN_OPTIONS=$options:verbosity=2 UBSAN_OPTIONS=print_stacktrace=1 SEMGRASP_TEST_REDUCED=1
    # log_threads: LeakSanitizer prints each range it scans, so the range it died in is the last.
    export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0:log_threads=1"
    # CPU hogs for the load of a full run: HOGS of them (default 2, the cores it was measured on).
    hogs=()
    for ((h = 0; h < ${HOGS:-2}; ++h)); do (while :; do :; done) & hogs+=($!); done
    trap 'if ((${#hogs[@]})); then kill "${hogs[@]}" 2>/dev/null || true; fi' EXIT
    # Two copies at a time, each with its own X server (the tests move the one pointer).
    for ((i = 0; i < runs; i += 2)); do
      pids=()
      xvfb-run -a -s "-screen 0 1920x1200x24" "$bin" --gtest_filter="$test" >"$out/run$i.log" 2>&1 &
      pids+=($!)
      if ((i + 1 < runs)); then
        sleep 2  # xvfb-run -a picks a free display number; starting both at once can pick the same
        xvfb-run -a -s "-screen 0 1920x1200x24" "$bin" --gtest_filter="$test" >"$out/run$((i + 1)).log" 2>&1 &
        pids+=($!)
      fi
      wait "${pids[@]}" || true
    done
    count() { { grep -lE "$1" "$out"/run*.log || true; } | wc -l; }
    crashed=$(count 'Tracer caught signal')
    passed=$(count '\[  PASSED  \] 1 test')
    # A real DTLS block is an ASan heap chunk (0x6000_0000_0000 and up); a misread one starts at
    # the value of ASan's chunk header (allocating thread << 32 | stack id), far below.
    misread=$(count '==DTLS [0-9]+ at 0x[0-4][0-9a-f]{11}-')
    echo "test body passed in $passed of $runs; tracer crashed in $crashed of $runs;" \
         "runs that scanned a misread TLS block: $misread of $runs"
    # Where each run's heap-allocated TLS blocks began, modulo 4096 (0x010 is the one misread).
    # In the GUI tests that is one block: libLLVM-15's 24 bytes of thread_local, malloc'd in the
    # main thread when llvmpipe first compiles a shader (48-byte chunks: 256 places in a page).
    echo "heap TLS blocks' start mod 4096, per run:"
    for f in "$out"/run*.log; do
      for begin in $(grep -o 'tls_beg: 0x6[0-9a-f]*' "$f" | cut -d' ' -f2); do
        printf ' 0x%03x' $((begin % 4096))
      done
      echo
    done | sort | uniq -c
    for f in $(grep -l 'Tracer caught signal' "$out"/run*.log || true); do
      echo "$(basename "$f"): $(grep -E '==DTLS [0-9]+ at' "$f" | tail -1 | sed 's/^==[0-9]*==//')" \
           "$(grep -o 'Tracer caught signal.*' "$f")"
    done
    ;;
  --steer)
    gui_args "$@"
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
    "${CC:-gcc}" -O1 -fPIC -shared tests/sanitizer/steer_llvm_tls.c -o "$work/libsteer.so" -ldl
    runtime=$("${CC:-gcc}" -print-file-name=libasan.so)
    echo "$runs runs of $test with the LLVM TLS block steered, ASAN_OPTIONS=$options"
    crashed=0 passed=0 clean=0
    for ((i = 0; i < runs; ++i)); do
      status=0
      ASAN_OPTIONS=$options UBSAN_OPTIONS=print_stacktrace=1 SEMGRASP_TEST_REDUCED=1 \
        LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0:log_threads=1" \
        xvfb-run -a -s "-screen 0 1920x1200x24" env LD_PRELOAD="$runtime $work/libsteer.so" \
        "$bin" --gtest_filter="$test" >"$work/run.log" 2>&1 || status=$?
      grep -q '\[  PASSED  \] 1 test' "$work/run.log" && passed=$((passed + 1))
      ((status == 0)) && clean=$((clean + 1))
      if grep -q 'Tracer caught signal' "$work/run.log"; then
        crashed=$((crashed + 1))
        echo "run $i: $(grep -E '==DTLS [0-9]+ at' "$work/run.log" | tail -1 | sed 's/^==[0-9]*==//')" \
             "$(grep -o 'Tracer caught signal.*' "$work/run.log")"
      fi
      grep -q '^steer:' "$work/run.log" || { echo "run $i: the block was not steered"; cat "$work/run.log"; exit 2; }
    done
    echo "test body passed in $passed of $runs; tracer crashed in $crashed of $runs;" \
         "process exited 0 in $clean of $runs"
    ;;
  *)
    runs=${1:-5}
    build_program
    with=$(preset_asan_options)
    bare=$(without_workaround "$with")
    echo "without the workaround (ASAN_OPTIONS=$bare): $(run_program "$bare" "$runs") of $runs exits crashed"
    crashes=$(run_program "$with" "$runs")
    echo "with the preset's options (ASAN_OPTIONS=$with): $crashes of $runs exits crashed"
    if [[ $(run_program "$bare" 1) == 0 ]]; then
      echo "this runtime does not crash without the workaround: it has the fix, the workaround can go"
    fi
    [[ $crashes == 0 ]]
    ;;
esac
