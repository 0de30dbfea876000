#!/bin/bash
# Builds the catkin workspace (Release, ccache, -j2). BINLOC_BUILD / BINLOC_DEVEL choose the
# build and devel folders, so that several builds can coexist.
set -euo pipefail
. "$(dirname "$0")/env.sh"
launcher=""
command -v ccache >/dev/null && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache"
mkdir -p "$BINLOC_BUILD"
cd "$BINLOC_BUILD"
if [ ! -f Makefile ]; then
  # catkin caches the test environment at configure time and leaves out paths that do not
  # exist yet; without this the Python tests of a fresh clone cannot import binloc_msgs.
  mkdir -p "$BINLOC_DEVEL/lib/python3/dist-packages"
  # The install space (scripts/check_install.sh) chains no other workspace: CMAKE_PREFIX_PATH empty.
  cmake "$BINLOC_ROOT/catkin_ws/src" -DCATKIN_DEVEL_PREFIX="$BINLOC_DEVEL" -DCATKIN_ENABLE_TESTING=ON \
    -DCMAKE_INSTALL_PREFIX="${BINLOC_INSTALL:-$BINLOC_ROOT/build/install}" -DCMAKE_PREFIX_PATH= \
    -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 $launcher >cmake.log || { tail -n 40 cmake.log; exit 1; }
fi
make -j"${BINLOC_JOBS:-2}" "$@"
