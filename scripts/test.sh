#!/bin/bash
# Checks the C++ style, builds and runs every test (gtest, rostest, Python) in a private network
# namespace, the fuzz smoke, the package checks (check_packages.sh: catkin_lint, declared
# dependencies, the install space) and the build without ROS (noros.sh), then gives the verdict with catkin_test_results
# (non-zero on any failure).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
format_status=0
"$here/check_format.sh" || format_status=$?
"$here/build.sh"
"$here/build.sh" tests
. "$here/env.sh"
rm -rf "$BINLOC_BUILD/test_results"
cd "$BINLOC_BUILD"
# run_tests always exits 0 when tests fail; the verdict comes from catkin_test_results.
"$here/in_netns.sh" make -j1 run_tests ${BINLOC_TEST_TARGETS:-} 2>&1 | tee "$BINLOC_BUILD/run_tests.log" | \
  grep -E "^(\[ *(RUN|OK|FAILED|PASSED) *\]|\[ROSTEST\]|\[ROSUNIT\]|-- run_tests|SUMMARY|FAIL|ERROR)" || true
# A short smoke of every fuzz harness, with every kept crash input (fuzz/regressions/).
fuzz_status=0
"$here/fuzz.sh" --smoke || fuzz_status=$?
# The workspace as ROS packages: catkin_lint, declared dependencies, the install space.
packages_status=0
"$here/check_packages.sh" || packages_status=$?
# The ROS-free core with plain CMake in build/noros, as on a machine without ROS.
noros_status=0
"$here/noros.sh" || noros_status=$?
echo
catkin_test_results --verbose "$BINLOC_BUILD/test_results" | tail -n 40
[ "$format_status" = 0 ] || { echo "C++ style check failed: run scripts/check_format.sh --fix"; exit 1; }
[ "$fuzz_status" = 0 ] || { echo "fuzz smoke failed (exit $fuzz_status): see build/fuzz/*.log"; exit 1; }
[ "$packages_status" = 0 ] || { echo "package checks failed (exit $packages_status): see build/packages/*.log"; exit 1; }
[ "$noros_status" = 0 ] || { echo "the build without ROS failed (exit $noros_status): see build/noros/*.log"; exit 1; }
