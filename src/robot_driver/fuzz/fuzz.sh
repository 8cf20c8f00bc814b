#!/usr/bin/env bash
# The driver's libFuzzer targets, built with clang, ASan and UBSan into build_fuzz/.
#   fuzz.sh build                   configure and build (incremental)
#   fuzz.sh list                    the target names
#   fuzz.sh run TARGET [SECONDS]    seed and run one target (default 14 s); non-zero on a crash
# scripts/test.sh records every target's run as a test result. Crash inputs are written to
# build_fuzz/artifacts/; reproduce one with build_fuzz/fuzz_TARGET FILE.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../../.." && pwd)"
BUILD="${ROBOT_DRIVER_FUZZ_BUILD:-$ROOT/build_fuzz}"
TARGETS=(nmea encoder_frames sonar_frames beacon_frames)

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
    seconds="${3:-14}"
    corpus="$BUILD/corpus/$target"
    seeds="$BUILD/seeds"
    mkdir -p "$corpus" "$seeds" "$BUILD/artifacts"
    "$BUILD/make_seeds" "$seeds"
    dict=()
    [ "$target" = nmea ] && dict=(-dict="$HERE/nmea.dict")
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
    # Runs stop at the time limit with exit 0; a crash, leak, sanitizer report, timeout or
    # violated invariant stops them with a non-zero exit and the input in artifacts/.
    "$BUILD/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 \
      -print_final_stats=1 -artifact_prefix="$BUILD/artifacts/$target-" "${dict[@]}" \
      "$corpus" "$seeds/$target"
    ;;
  *)
    sed -n '2,7p' "$0"
    exit 2
    ;;
esac
