#!/usr/bin/env bash
# Runs the robot mission; installs the dependencies and builds first, as needed.
#   scripts/mission.sh                      the simulated mission (default)
#   scripts/mission.sh --hardware           on the real robot's boards
#   scripts/mission.sh --bag FILE.bag       process a recording instead
#   options: --duration S (default 30), --output DIR (default ./output), --no-build
# Outputs (the recorded bag and the mission's products) go to the output folder.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/common.sh"

mode=sim
bag=""
duration=30
output="$PWD/output"
build_first=1
while [ $# -gt 0 ]; do
  case "$1" in
    --hardware) mode=hardware ;;
    --bag) mode=bag; bag="$(realpath "${2:?--bag needs a file}")"; shift ;;
    --duration) duration="${2:?--duration needs seconds}"; shift ;;
    --output) output="${2:?--output needs a folder}"; shift ;;
    --no-build) build_first=0 ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "mission.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
if [ "$mode" = bag ] && [ ! -f "$bag" ]; then
  echo "mission.sh: no such bag: $bag" >&2; exit 2
fi

if [ "$build_first" = 1 ]; then
  "$ROOT/scripts/build.sh"
fi
mkdir -p "$output"
output="$(realpath "$output")"
set +u
source "$ROOT/devel/setup.bash"
set -u
# A private ROS master for the mission unless the user points at one.
export ROS_MASTER_URI="${FUSION_MISSION_MASTER_URI:-http://localhost:11411}"
echo "mission: mode=$mode duration=${duration}s output=$output"
roslaunch "$ROOT/launch/mission.launch" mode:=$mode bag:="$bag" duration:=$duration \
  output_dir:="$output" &
launch_pid=$!
trap 'kill -INT $launch_pid 2>/dev/null || true; wait $launch_pid 2>/dev/null || true' INT TERM
wait $launch_pid
echo "mission: outputs in $output:"
ls -l "$output"
