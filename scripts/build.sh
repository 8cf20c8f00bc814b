#!/usr/bin/env bash
# Builds the workspace, installing what it needs first.
#   scripts/build.sh              catkin_make into build/ and devel/ (the default)
#   scripts/build.sh --sanitize   ASan + UBSan build into build_sanitize/ and devel_sanitize/
#   scripts/build.sh --colcon     colcon build into build_colcon/, install_colcon/, log_colcon/
#   scripts/build.sh --tests      also build the test executables (with --colcon: also
#                                 configure with testing on; without, testing is off)
# FUSION_CMAKE_ARGS adds CMake arguments (e.g. -DFUSION_CCACHE=OFF to measure as on CI).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/common.sh"

tool=catkin
sanitize=OFF
with_tests=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=ON ;;
    --colcon) tool=colcon ;;
    --tests) with_tests=1 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "build.sh: unknown argument '$arg'" >&2; exit 2 ;;
  esac
done

"$ROOT/scripts/setup.sh"
cd "$ROOT"

if [ "$tool" = colcon ]; then
  # colcon builds every package in isolation; src/CMakeLists.txt (catkin_make's top level)
  # is not a package, so the package folders are passed explicitly. Without --tests the
  # packages are configured and built with testing off, as a release build does.
  testing=(-DCATKIN_ENABLE_TESTING=OFF)
  skip_tests=(--catkin-skip-building-tests)
  if [ "$with_tests" = 1 ]; then testing=(); skip_tests=(); fi
  colcon --log-base log_colcon build --build-base build_colcon --install-base install_colcon \
    --paths src/*/ "${skip_tests[@]}" --cmake-args \
    -DCMAKE_BUILD_TYPE="${FUSION_COLCON_BUILD_TYPE:-RelWithDebInfo}" -DFUSION_SANITIZE=$sanitize \
    "${testing[@]}" ${FUSION_CMAKE_ARGS:-}
  exit 0
fi

if [ "$sanitize" = ON ]; then
  build=build_sanitize; devel=devel_sanitize; type=Debug
else
  build=build; devel=devel; type=RelWithDebInfo
fi
# One ninja run for the libraries, nodes and tests: its scheduler keeps both cores busy
# across the whole graph (two runs wait for the last link of the first).
targets=(all)
[ "$with_tests" = 1 ] && targets+=(tests)
catkin_make -C "$ROOT" --use-ninja --build "$build" \
  -DCATKIN_DEVEL_PREFIX="$ROOT/$devel" -DCMAKE_BUILD_TYPE=$type -DFUSION_SANITIZE=$sanitize \
  ${FUSION_CMAKE_ARGS:-} "${targets[@]}" -j"$FUSION_JOBS"
