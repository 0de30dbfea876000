#!/bin/bash
# Part of make test: the workspace as ROS packages (README "Installing"). catkin_lint on every
# package (no error, no warning), the dependency check (package.xml files, their uses and
# debian-packages.txt agree: check_dependencies.py) and its own tests, then the install space
# (check_install.sh). Each is a JUnit result in the catkin test results, so catkin_test_results
# counts it; the exit status is non-zero when one fails.
set -uo pipefail
. "$(dirname "$0")/env.sh"
results="$BINLOC_BUILD/test_results/packages"
logs="$BINLOC_ROOT/build/packages"
mkdir -p "$results" "$logs"
failed=0
check() {  # check NAME COMMAND...: runs it, writes $results/NAME.xml
  local name=$1 status=0 start=$SECONDS
  shift
  "$@" >"$logs/$name.log" 2>&1 || status=$?
  local elapsed=$((SECONDS - start))
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<testsuite name=\"packages_$name\" tests=\"1\" failures=\"$([ $status = 0 ] && echo 0 || echo 1)\" errors=\"0\" time=\"$elapsed\">"
    echo "  <testcase classname=\"packages\" name=\"$name\" time=\"$elapsed\">"
    [ "$status" = 0 ] || echo "    <failure message=\"$name exited $status; see $logs/$name.log\"><![CDATA[$(tail -n 40 "$logs/$name.log" | sed 's/]]>/]]]]><![CDATA[>/g')]]></failure>"
    echo "  </testcase>"
    echo "</testsuite>"
  } >"$results/$name.xml"
  echo "packages $name: $([ $status = 0 ] && echo ok || echo FAILED) in ${elapsed} s ($(tail -n 1 "$logs/$name.log"))"
  [ "$status" = 0 ] || failed=1
}
# catkin_lint prints warnings and errors; exit status 1 only on errors: any line of either fails.
lint() {
  catkin_lint "$BINLOC_ROOT/catkin_ws/src" 2>&1 | tee /dev/stderr | { ! grep -E ': (error|warning): '; } >/dev/null
}
check catkin_lint lint
check dependencies /usr/bin/python3 "$BINLOC_ROOT/scripts/check_dependencies.py"
check dependencies_checker /usr/bin/python3 "$BINLOC_ROOT/scripts/test_check_dependencies.py"
check install_space "$BINLOC_ROOT/scripts/check_install.sh"
exit $failed
