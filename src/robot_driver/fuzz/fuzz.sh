#!/usr/bin/env bash
# The driver's libFuzzer targets, built with clang, ASan and UBSan into build_fuzz/.
#   fuzz.sh build                   configure and build (incremental)
#   fuzz.sh list                    the target names
#   fuzz.sh run TARGET [SECONDS]    seed and run one target (default 14 s); non-zero on a crash
#   fuzz.sh long [RUNS] [TARGET..]  RUNS inputs (default 1000000) per target, one after the
#                                   other (default: all); prints a table of the counts.
#                                   Inputs up to FUZZ_MAX_LEN bytes (default 512: several
#                                   frames or sentences; longer ones only run slower)
# scripts/test.sh records every target's short run as a test result; scripts/fuzz.sh is the
# long run. Crash inputs are written to build_fuzz/artifacts/; reproduce one with
# build_fuzz/fuzz_TARGET FILE. Every target prints a "fuzz tally" line at its end (how often
# its oracles ran: fuzz_checks.h).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../../.." && pwd)"
BUILD="${ROBOT_DRIVER_FUZZ_BUILD:-$ROOT/build_fuzz}"
TARGETS=(nmea encoder_frames sonar_frames beacon_frames wheel_counter_tracker)

# fuzz TARGET LIBFUZZER_ARGS...: seeds, dictionary, sanitizer options, then the run. Runs
# stop at their limit with exit 0; a crash, leak, sanitizer report, timeout or violated
# invariant stops them with a non-zero exit and the input in artifacts/.
fuzz() {
  local target="$1"
  shift
  local corpus="$BUILD/corpus/$target" seeds="$BUILD/seeds"
  mkdir -p "$corpus" "$seeds" "$BUILD/artifacts"
  "$BUILD/make_seeds" "$seeds"
  local dict=()
  [ "$target" = nmea ] && dict=(-dict="$HERE/nmea.dict")
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}" \
    "$BUILD/fuzz_$target" -timeout=10 -rss_limit_mb=1024 -print_final_stats=1 \
    -artifact_prefix="$BUILD/artifacts/$target-" "${dict[@]}" "$@" "$corpus" "$seeds/$target"
}

case "${1:-}" in
  build)
    cmake -S "$HERE" -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo
    cmake --build "$BUILD" -j "${FUZZ_JOBS:-1}"
    ;;
  list)
    echo "${TARGETS[@]}"
    ;;
  run)
    target="${2:?usage: fuzz.sh run TARGET [SECONDS]}"
    fuzz "$target" -max_total_time="${3:-14}"
    ;;
  long)
    runs="${2:-1000000}"
    shift $(( $# < 2 ? $# : 2 ))
    selected=("$@")
    [ ${#selected[@]} -gt 0 ] || selected=("${TARGETS[@]}")
    logs="$BUILD/long"
    mkdir -p "$logs"
    failed=0
    rows=()
    for target in "${selected[@]}"; do
      start=$(date +%s)
      status=0
      fuzz "$target" -runs="$runs" -max_len="${FUZZ_MAX_LEN:-512}" >"$logs/$target.log" 2>&1 ||
        status=$?
      seconds=$(( $(date +%s) - start ))
      inputs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$logs/$target.log" | tail -1)
      tally=$(sed -n 's/^fuzz tally [a-z_]*: //p' "$logs/$target.log" | tail -1)
      [ "$status" = 0 ] || failed=1
      rows+=("$target | ${inputs:-?} inputs | exit $status | ${seconds} s | ${tally:-no tally}")
      echo "${rows[-1]}"
    done
    echo
    echo "long fuzz run, $runs inputs per target (logs in $logs):"
    printf '  %s\n' "${rows[@]}"
    exit "$failed"
    ;;
  *)
    sed -n '2,14p' "$0"
    exit 2
    ;;
esac
