#!/bin/bash
# The ROS-free core built and tested with plain CMake, as on a machine without ROS (README
# "Without ROS"): binloc_core's modules, CLIs and gtests in build/noros (BINLOC_NOROS_BUILD),
# run by ctest with the check that nothing of it read a ROS header or links a ROS library.
# Part of make test (its verdict is ctest's, not catkin_test_results'): non-zero on any failure.
set -euo pipefail
. "$(dirname "$0")/env.sh"
build="${BINLOC_NOROS_BUILD:-$BINLOC_ROOT/build/noros}"
start=$SECONDS
# No ROS variable of the sourced devel space (CMAKE_PREFIX_PATH, ROS_*, PYTHONPATH) reaches it.
clean_env=(env -i PATH=/usr/bin:/bin HOME="$HOME")
mkdir -p "$build"
if [ ! -f "$build/Makefile" ]; then
  # The benchmarks are left out here: make bench builds and runs them in the catkin workspace.
  "${clean_env[@]}" cmake -S "$BINLOC_ROOT/catkin_ws/src/binloc_core" -B "$build" -DBINLOC_ROS=OFF \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
    $(command -v ccache >/dev/null && echo -DCMAKE_CXX_COMPILER_LAUNCHER=ccache) >"$build/cmake.log" ||
    { tail -n 30 "$build/cmake.log"; exit 1; }
fi
"${clean_env[@]}" make -C "$build" -j"${BINLOC_JOBS:-2}" --no-print-directory >"$build/make.log" 2>&1 ||
  { tail -n 30 "$build/make.log"; exit 1; }
status=0
(cd "$build" && "${clean_env[@]}" ctest --output-on-failure) >"$build/ctest.log" 2>&1 || status=$?
grep -E "tests passed|\*\*\*Failed|Not Run|Timeout" "$build/ctest.log" || true
[ "$status" = 0 ] || tail -n 40 "$build/ctest.log"

# The check can fail: on the catkin build's binloc_replay, whose bag_recording.cpp reads rosbag
# and tf2 and which links librosbag_storage, it must name ROS in both (skipped when the catkin
# workspace is not built).
replay_cli="$BINLOC_BUILD/binloc_core/src/replay/CMakeFiles/binloc_replay_cli.dir"
if [ -d "$replay_cli" ]; then
  log="$build/check_catkin_replay.log"
  if "$BINLOC_ROOT/catkin_ws/src/binloc_core/test/no_ros/check_no_ros.py" --source-dir \
      "$BINLOC_ROOT/catkin_ws/src/binloc_core" "$replay_cli" "$BINLOC_DEVEL/bin/binloc_replay" >"$log" 2>&1 ||
     ! grep -q "rosbag/bag.h: .*(source ros-ros-comm): ROS, read by" "$log" ||
     ! grep -q "librosbag_storage.*(source ros-ros-comm): ROS, linked by" "$log"; then
    echo "noros: check_no_ros.py did not find rosbag in the catkin build's binloc_replay; see $log"
    status=1
  fi
fi
echo "noros: plain CMake build and tests in $((SECONDS - start)) s (exit $status)"
exit "$status"
