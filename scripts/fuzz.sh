#!/usr/bin/env bash
# The long fuzz run: builds the driver's libFuzzer targets (clang, ASan + UBSan) and runs
# each for RUNS inputs (default 10^6), one after the other.
#   scripts/fuzz.sh [--runs N] [TARGET...]
# The short run (14 s per target) is part of scripts/test.sh. Results: src/robot_driver/README.md.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/common.sh"
runs=1000000
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="${2:?--runs needs a number}"; shift ;;
    -h|--help) sed -n '2,5p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown argument '$1'" >&2; exit 2 ;;
    *) targets+=("$1") ;;
  esac
  shift
done
fuzz="$ROOT/src/robot_driver/fuzz/fuzz.sh"
"$fuzz" build
exec "$fuzz" long "$runs" "${targets[@]}"
