#!/usr/bin/env bash
# Reproduces the thesis's chapter-3 experiments (Case 1, Case 2 exp. 1 and 2, plus a biased
# compass) with a fixed seed: tables 3-1..3-9 (tables.md, tables_*.csv), trajectory and
# covariance plots (PNG) and a metrics summary. Builds fusion_core first if needed.
#   scripts/thesis_experiments.sh [--output DIR] [--config FILE] [--seed N]
# Default output: output/thesis/. The harness is src/fusion_core/src/experiments (headers in
# include/fusion_core/experiments); see docs/state_fusion.md.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/common.sh"

output="$ROOT/output/thesis"
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --output) output="$2"; shift 2 ;;
    --config|--seed) args+=("$1" "$2"); shift 2 ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "thesis_experiments.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

tool="$ROOT/devel/lib/fusion_core/fusion_core_thesis_experiments"
"$ROOT/scripts/setup.sh"
if [ ! -f "$ROOT/build/build.ninja" ]; then
  "$ROOT/scripts/build.sh"
fi
catkin_make -C "$ROOT" --use-ninja --build build -DCATKIN_DEVEL_PREFIX="$ROOT/devel" \
  fusion_core_thesis_experiments -j"$FUSION_JOBS" > /dev/null

mkdir -p "$output"
"$tool" --output "$output" "${args[@]}"
/usr/bin/python3 "$ROOT/scripts/plot_thesis_experiments.py" "$output"
echo "tables: $output/tables.md"
