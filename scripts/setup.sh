#!/usr/bin/env bash
# Installs every system dependency of the workspace from Debian 12's packages.
# Idempotent: when every package is already installed it only runs dpkg-query and exits.
set -euo pipefail

PACKAGES=(
  # build tools
  build-essential cmake catkin python3-catkin-pkg colcon python3-colcon-ros
  python3-colcon-cmake python3-colcon-package-selection python3-colcon-test-result python3-colcon-output
  clang clang-format libclang-rt-14-dev googletest libgtest-dev libbenchmark-dev
  # ROS 1 core and messages
  ros-base-dev ros-core-dev libnodeletlib-dev libtf2-ros-dev libtf2-geometry-msgs-dev
  libtf2-eigen-dev librostest-dev python3-rostest librosbag-dev python3-rosbag
  python3-rospy python3-roslaunch python3-rostopic python3-rosnode rosbash
  libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libstd-srvs-dev
  libvisualization-msgs-dev libdiagnostic-msgs-dev libmap-msgs-dev libmove-base-msgs-dev
  libactionlib-dev libdiagnostic-updater-dev python3-diagnostic-updater
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  libmessage-filters-dev libimage-transport-dev libcv-bridge-dev
  ros-robot-state-publisher liburdf-dev   # the URDF's transforms (robot_driver/launch)
  # libraries
  libeigen3-dev liboctomap-dev octomap-tools libopencv-dev libyaml-cpp-dev
  libgeographiclib-dev libboost-system-dev libboost-thread-dev
  # python for tests, plots and the differential NMEA test
  python3-pytest python3-numpy python3-matplotlib python3-yaml python3-nmea2 python3-serial
  python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs
  python3-diagnostic-msgs python3-visualization-msgs python3-map-msgs python3-tf2-ros
  python3-tf2-msgs python3-rosgraph-msgs python3-std-srvs python3-cv-bridge python3-rosnode
  python3-nodelet python3-rosbag
  python3-actionlib python3-actionlib-msgs python3-move-base-msgs   # the planner rostests
  # visualisation under a virtual display
  rviz xvfb imagemagick ninja-build
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
