#!/bin/bash
# The install space as an integrator gets it (README "Installing"): the workspace installed into a
# fresh prefix (BINLOC_INSTALL, build/install; emptied first), no installed text file naming the
# clone's sources or devel space, and then, in a fresh shell that sources only the prefix's
# setup.bash: binloc_sim and binloc_replay run from it, and `roslaunch binloc_system sim.launch
# headless:=true` (in the private network namespace) ends a short Localize goal with success.
# Part of make test (scripts/check_packages.sh). Exit 1 names the failing step and its log.
set -euo pipefail
. "$(dirname "$0")/env.sh"
prefix="${BINLOC_INSTALL:-$BINLOC_ROOT/build/install}"
work="$BINLOC_ROOT/build/install_check"
rm -rf "$prefix" "$work"
mkdir -p "$work"
start=$SECONDS
# catkin writes the prefix, and the workspaces of CMAKE_PREFIX_PATH to chain, into the install
# space at configure time: this prefix, and no workspace (not the devel space env.sh sourced).
if ! grep -qx "CMAKE_INSTALL_PREFIX:PATH=$prefix" "$BINLOC_BUILD/CMakeCache.txt" ||
   ! grep -qx "CMAKE_PREFIX_PATH:UNINITIALIZED=" "$BINLOC_BUILD/CMakeCache.txt"; then
  cmake -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_PREFIX_PATH= "$BINLOC_BUILD" >"$work/cmake.log" ||
    { tail -n 20 "$work/cmake.log"; exit 1; }
fi
make -C "$BINLOC_BUILD" -j"${BINLOC_JOBS:-2}" install >"$work/install.log" 2>&1 ||
  { echo "install: make install failed; the end of $work/install.log:"; tail -n 20 "$work/install.log"; exit 1; }
echo "install: make install into $prefix in $((SECONDS - start)) s"
leaks=$(grep -rIl -e "$BINLOC_ROOT/catkin_ws/src" -e "$BINLOC_DEVEL" "$prefix" || true)
if [ -n "$leaks" ]; then
  echo "install: these installed files name the clone's sources or devel space (an install rule or a"
  echo "configured file takes a build-tree path; configure them for the install space):"
  echo "$leaks"
  exit 1
fi
# A fresh shell: nothing of this one's environment but the prefix's setup.bash.
env -i HOME="$HOME" PATH=/usr/sbin:/usr/bin:/sbin:/bin BINLOC_ROS_PORT="${BINLOC_ROS_PORT:-}" \
  bash --noprofile --norc -c '
  set -eu
  prefix=$1 work=$2 netns=$3 bag=$4
  set +u; . "$prefix/setup.bash"; set -u
  for tool in binloc_sim binloc_replay; do
    [ "$(command -v $tool)" = "$prefix/bin/$tool" ] || { echo "install: $tool is not the installed one: $(command -v $tool)"; exit 1; }
  done
  share=$(rospack find binloc_core)
  [ "$share" = "$prefix/share/binloc_core" ] || { echo "install: rospack finds binloc_core in $share"; exit 1; }
  binloc_sim --scenario "$share/scenarios/short_front_left.yaml" --strategy info_gradient --seed 1 \
    --out "$work/sim.csv" >"$work/sim.log" 2>&1 || { echo "install: binloc_sim failed; see $work/sim.log"; exit 1; }
  binloc_replay --bag "$bag" --out "$work/replay.csv" >"$work/replay.log" 2>&1 ||
    { echo "install: binloc_replay --bag failed; see $work/replay.log"; exit 1; }
  for csv in sim replay; do
    [ "$(wc -l <"$work/$csv.csv")" -gt 10 ] || { echo "install: $work/$csv.csv has no rows"; exit 1; }
  done
  echo "install: binloc_sim ($(($(wc -l <"$work/sim.csv") - 1)) rows) and binloc_replay --bag ($(($(wc -l <"$work/replay.csv") - 1)) rows) from the install space"
  "$netns" bash -c "
    PYTHONUNBUFFERED=1 roslaunch binloc_system sim.launch headless:=true entropy_threshold:=-2.0 timeout:=60 >\"$work/sim_launch.log\" 2>&1 &
    launch=\$!
    trap \"kill -INT \$launch 2>/dev/null; wait \$launch 2>/dev/null\" EXIT
    for _ in \$(seq 1200); do
      grep -q \"localize: ended\" \"$work/sim_launch.log\" && break
      kill -0 \$launch 2>/dev/null || break
      sleep 0.1
    done
    grep -q \"localize: ended (success\" \"$work/sim_launch.log\"
  " || { echo "install: roslaunch binloc_system sim.launch: no successful Localize within 120 s; the end of $work/sim_launch.log:"
         grep "localize:" "$work/sim_launch.log" | tail -n 5; tail -n 10 "$work/sim_launch.log"; exit 1; }
  grep "localize: ended\|localize: track" "$work/sim_launch.log" | sed "s/^.*localize:/install: sim.launch: localize:/" | head -n 3
' check_install "$prefix" "$work" "$BINLOC_ROOT/scripts/in_netns.sh" "$BINLOC_ROOT/rosbag_fixtures/static.bag"
echo "install: the install space passed in $((SECONDS - start)) s"
