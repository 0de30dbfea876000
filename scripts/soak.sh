#!/bin/bash
# make soak: launch/sim.launch headless with info_gradient for SOAK_S seconds (3600), the source
# re-placed every few minutes and a fault injected in each placement in turn (CAN frames dropped,
# heartbeat stopped, over-current, bus-off, audio stall, sound card unplugged, tf paused), bags in
# segments; the report goes to out/soak/report.md and report.json. Exit status non-zero when a
# goal of the soak is missed (the report says which). All of it in the private network namespace.
set -euo pipefail
. "$(dirname "$0")/env.sh"
out="${SOAK_OUT:-$BINLOC_ROOT/out/soak}"
mkdir -p "$out"
exec "$BINLOC_ROOT/scripts/in_netns.sh" /usr/bin/python3 "$BINLOC_ROOT/catkin_ws/src/binloc_system/scripts/soak.py" \
  --duration "${SOAK_S:-3600}" --out "$out" --seed "${SOAK_SEED:-1}"
