#!/bin/bash
# sim_record.sh OUT.bag SECONDS [sim.launch ARG:=VALUE ...]
# Runs sim.launch (binloc_system) headless in the private network namespace, records OUT.bag and stops
# SECONDS after the bring-up client sent its Localize goal (start-up time varies, so the clock
# starts there). make demo and the bag fixtures (rosbag_fixtures/README.md) are made with it.
set -euo pipefail
. "$(dirname "$0")/env.sh"
if [ $# -lt 2 ]; then echo "usage: $0 OUT.bag SECONDS [sim.launch ARG:=VALUE ...]" >&2; exit 2; fi
bag="$(realpath -m "$1")"
seconds="$2"
shift 2
mkdir -p "$(dirname "$bag")"
rm -f "$bag"
log="${bag%.bag}.log"
"$(dirname "$0")/in_netns.sh" bash -c '
  bag=$1 seconds=$2 log=$3
  shift 3
  roslaunch binloc_system sim.launch headless:=true record:="$bag" "$@" >"$log" 2>&1 &
  launch=$!
  trap "kill -INT $launch 2>/dev/null; wait $launch" EXIT
  for _ in $(seq 1200); do grep -q "localize: goal strategy" "$log" && break; sleep 0.1; done
  if ! grep -q "localize: goal strategy" "$log"; then
    echo "sim_record: the Localize goal was never sent within 120 s; the end of $log:" >&2
    tail -n 20 "$log" >&2
    exit 1
  fi
  sleep "$seconds"
' sim_record "$bag" "$seconds" "$log" "$@"
[ -f "$bag" ] || { echo "sim_record: no bag was written; see $log" >&2; exit 1; }
