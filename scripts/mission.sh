#!/usr/bin/env bash
# Runs the robot mission; installs the dependencies and builds first, as needed.
#   scripts/mission.sh                      the simulated mission (default)
#   scripts/mission.sh --hardware           on the real robot's boards
#   scripts/mission.sh --bag FILE.bag       process a recording instead
#   options: --duration S (default 75: the lab route to its end), --output DIR (default
#            ./output), --world lab|corridor|hall, --real-time-factor R, --no-build
# Outputs go to the output folder: mission.bag (sim, hardware) and the fused environment map
# map.pgm + map.yaml (map_server), map_probability.png + .yaml (the beliefs, map_server scale
# mode), map.bt and map.ot (OctoMap) and map.png, which scripts/mission_end.py
# asks the environment fusion for at the end of the mission (sim and bag modes).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/common.sh"

mode=sim
bag=""
duration=75
world=lab
rtf=1.0
output="$PWD/output"
build_first=1
while [ $# -gt 0 ]; do
  case "$1" in
    --hardware) mode=hardware ;;
    --bag) mode=bag; bag="$(realpath "${2:?--bag needs a file}")"; shift ;;
    --duration) duration="${2:?--duration needs seconds}"; shift ;;
    --output) output="${2:?--output needs a folder}"; shift ;;
    --world) world="${2:?--world needs a name}"; shift ;;
    --real-time-factor) rtf="${2:?--real-time-factor needs a number}"; shift ;;
    --no-build) build_first=0 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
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
  output_dir:="$output" world:=$world real_time_factor:=$rtf &
launch_pid=$!
trap 'kill -INT $launch_pid 2>/dev/null || true; wait $launch_pid 2>/dev/null || true' INT TERM
if [ "$mode" != hardware ]; then
  # The end of the mission: save the fused map, then stop the launch (the recorder closes
  # the bag on SIGINT). If the launch ends first, the helper goes with it.
  python3 "$ROOT/scripts/mission_end.py" --mode $mode --duration "$duration" \
    --prefix "$output/map" &
  end_pid=$!
  while kill -0 $launch_pid 2>/dev/null && kill -0 $end_pid 2>/dev/null; do sleep 0.5; done
  if kill -0 $end_pid 2>/dev/null; then
    kill $end_pid 2>/dev/null || true
  else
    wait $end_pid || echo "mission: the map was not saved" >&2
    kill -INT $launch_pid 2>/dev/null || true
  fi
fi
wait $launch_pid || true
echo "mission: outputs in $output:"
ls -l "$output"
