#!/usr/bin/env bash
# Runs every test of the workspace and prints one summary; exits non-zero if anything failed.
# Installs the dependencies and builds first, as needed.
#   scripts/test.sh              gtest, pytest, rostest and the clang-format check
#   scripts/test.sh --sanitize   the same on an ASan + UBSan build (build_sanitize/)
#   scripts/test.sh --no-build   run the tests of the existing build
#   scripts/test.sh --no-colcon  skip the check that colcon also builds the workspace
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/common.sh"

sanitize=0
build_first=1
colcon_check=1
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    --no-build) build_first=0 ;;
    --no-colcon) colcon_check=0 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown argument '$arg'" >&2; exit 2 ;;
  esac
done

if [ "$sanitize" = 1 ]; then
  build=build_sanitize; devel=devel_sanitize; build_flags=(--sanitize)
  # The nodelet manager and Python are not instrumented: launch files preload the sanitizer
  # runtime into the manager (launch/include/nodelet_manager.launch).
  export FUSION_SANITIZER_PRELOAD="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
  export LSAN_OPTIONS="suppressions=$ROOT/scripts/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
else
  build=build; devel=devel; build_flags=()
fi

# Each phase's wall time, printed at the end with the whole command's.
start=$(date +%s)
phases=()
phase_start=$start
phase_done() {
  local now
  now=$(date +%s)
  phases+=("$(printf '%-28s %5d s' "$1" $(( now - phase_start )))")
  phase_start=$now
}

if [ "$build_first" = 1 ]; then
  "$ROOT/scripts/build.sh" "${build_flags[@]}" --tests
  phase_done "setup, catkin build + tests"
fi

results="$ROOT/$build/test_results"
rm -rf "$results/build" "$results/format" "$results/fuzz"
mkdir -p "$results"
cd "$ROOT"

format_status=0
python3 "$ROOT/scripts/check_format.py" "$results/format/format-clang-format.xml" "$ROOT" \
  || format_status=$?
phase_done "clang-format check"

# The README builds with catkin_make; colcon must build and install every package of the
# same sources too. The catkin build above already compiled the tests, so colcon builds the
# packages with testing off, unoptimised (None: no -O, no -g), as a check only. It runs
# niced in the background while the fuzz targets build and run (one core each), and is
# waited for before the rostests start, so that it never competes with them.
colcon_pid=""
if [ "$colcon_check" = 1 ] && [ "$sanitize" = 0 ]; then
  nice -n 19 python3 "$ROOT/scripts/record_result.py" "$results/build/check-colcon_build.xml" \
    colcon_build -- env FUSION_COLCON_BUILD_TYPE=None "$ROOT/scripts/build.sh" --colcon &
  colcon_pid=$!
fi

# libFuzzer targets of the driver's parsers (clang, ASan + UBSan), about 14 s each; the
# long run is scripts/fuzz.sh.
fuzz="$ROOT/src/robot_driver/fuzz/fuzz.sh"
if FUZZ_JOBS=1 python3 "$ROOT/scripts/record_result.py" \
    "$results/fuzz/fuzz-build.xml" fuzz_build -- "$fuzz" build; then
  for target in $("$fuzz" list); do
    python3 "$ROOT/scripts/record_result.py" "$results/fuzz/fuzz-$target.xml" "fuzz_$target" \
      -- "$fuzz" run "$target" 14 || true
  done
fi
phase_done "fuzz build + short runs"

if [ -n "$colcon_pid" ]; then
  if ! wait "$colcon_pid"; then
    echo "colcon build failed; its log: $results/build/check-colcon_build.log" >&2
  fi
  phase_done "colcon build + install (rest)"
fi

# Tests run one at a time (-j1): every rostest starts its own ROS master.
catkin_make -C "$ROOT" --use-ninja --build "$build" -DCATKIN_DEVEL_PREFIX="$ROOT/$devel" \
  run_tests -j1
phase_done "gtest, pytest, rostest"

echo
verdict=0
catkin_test_results "$results" || verdict=$?
python3 "$ROOT/scripts/test_summary.py" "$results" || verdict=1
[ "$format_status" = 0 ] || verdict=1
echo
printf '%s\n' "${phases[@]}"
total=$(( $(date +%s) - start ))
printf 'test command took %d s (%d min %02d s) in total, on %s cores\n' \
  "$total" $(( total / 60 )) $(( total % 60 )) "$FUSION_JOBS"
exit "$verdict"
