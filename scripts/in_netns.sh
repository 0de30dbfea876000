#!/bin/bash
# Runs a command in a private network namespace with only loopback (multicast routed to lo), a
# ROS master port of its own and LCM on loopback, so that no test traffic leaves the machine
# and parallel runs or a developer's own roscore do not collide. As root: unshare -n. As another
# user: unshare -rn (a user namespace, root only inside it). Where user namespaces are disabled:
# in the host's network, said on stderr, still with the master, every node and LCM on loopback
# (ROS_IP, ROS_MASTER_URI 127.0.0.1, LCM ttl=0), so nothing is sent beyond this host either.
set -euo pipefail
if [ "${BINLOC_IN_NETNS:-0}" = 1 ]; then exec "$@"; fi
port="${BINLOC_ROS_PORT:-$((20000 + $$ % 20000))}"
private=1
if [ "$(id -u)" = 0 ]; then
  ns=(unshare -n)
elif unshare -rn true 2>/dev/null; then
  ns=(unshare -rn)
else
  echo "in_netns: unshare -rn refused (user namespaces disabled?): running in the host's network namespace," \
    "with ROS and LCM on loopback only" >&2
  ns=()
  private=0
fi
exec "${ns[@]}" env BINLOC_IN_NETNS=1 BINLOC_NETNS_PRIVATE=$private BINLOC_ROS_PORT="$port" bash -c '
  set -e
  if [ "$BINLOC_NETNS_PRIVATE" = 1 ]; then
    ip link set lo up
    ip link set lo multicast on
    ip route add 224.0.0.0/4 dev lo
  fi
  export ROS_MASTER_URI=http://127.0.0.1:$BINLOC_ROS_PORT ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
  export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0"
  exec "$@"' bash "$@"
