#!/usr/bin/env bash
# Builds (if needed) and runs every google-benchmark binary of the workspace, each on one
# core, and prints their figures. Targets are stated in the docs of each area
# (docs/state_fusion.md, docs/environment_fusion.md, docs/robot_driver.md, docs/simulator.md,
# docs/planner.md); every benchmark measures its baseline (e.g. OctoMap's updateNode, or grid A*
# for the planner) in the same run.
#   scripts/bench.sh                 all benchmarks
#   scripts/bench.sh PATTERN         only binaries whose name contains PATTERN
#   scripts/bench.sh PATTERN -- ARGS extra google-benchmark arguments
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/common.sh"

pattern="${1:-}"
shift || true
if [ "${1:-}" = "--" ]; then shift; fi
extra=("$@")

"$ROOT/scripts/build.sh"
mapfile -t binaries < <(find "$ROOT/devel/lib" -type f -executable -name "*_bench_*" | sort)
if [ ${#binaries[@]} -eq 0 ]; then
  echo "bench.sh: no benchmark binaries found under devel/lib" >&2
  exit 1
fi
core=$(( $(nproc) - 1 ))
ran=0
for binary in "${binaries[@]}"; do
  name="$(basename "$binary")"
  if [ -n "$pattern" ] && [[ "$name" != *"$pattern"* ]]; then
    continue
  fi
  echo "==================== $name (core $core) ===================="
  taskset -c "$core" "$binary" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    "${extra[@]}"
  ran=$((ran + 1))
done
[ "$ran" -gt 0 ] || { echo "bench.sh: no benchmark matches '$pattern'" >&2; exit 1; }
