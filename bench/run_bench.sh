#!/bin/bash
# The performance suite behind `make bench` (issue 10). Expects a built workspace (make bench
# builds first) and writes bench/RESULTS.md and bench/*.png. Steps:
#   1. the Python environment bench/.venv (Debian's python3 -m venv, bench/requirements.txt);
#   2. the comparison tools (catkin_ws/src/binloc_core/bench/peers, built against the devel space);
#   3. the test frames: KEMAR, band noise and espeak-ng speech, SNR 0/10/20 dB, 36 azimuths;
#   4. our stage 1 and the peers on those frames (bench/peers.py);
#   5. every *_bench program of the devel space and the stage-1 scaling benchmark (Google
#      Benchmark JSON; whole-run benchmarks as text), each in the private network namespace;
#   6. whole-system figures (bench/system.py): replay, simulator, nodelet manager memory;
#   7. the broad-condition Monte Carlo of issue #18 (bench/scenes/monte_carlo.py: rendered scenes
#      through binloc_replay; the scenes are cached in bench/.scenes_cache, so only the first run
#      renders them, about 30 CPU-minutes; BINLOC_BENCH_SCENE_SEEDS seeds per condition, default 20);
#   8. the paper's condition: binloc_eval.py's Monte Carlo of the strategies (binloc_sim, 50 seeds,
#      BINLOC_BENCH_PAPER_SEEDS) and its figures in docs/figures;
#   9. bench/report.py: RESULTS.md and the plots.
# BINLOC_BENCH_NICE (default 0) runs every measurement under `nice -n`, for a shared machine;
# BINLOC_BENCH_COMPONENT_LOADS (default "none other") the component latency runs: idle machine,
# stress-ng on the other core.
# Intermediate files go to bench/work/ (git-ignored).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/../scripts/env.sh"
work="$here/work"
niceness="${BINLOC_BENCH_NICE:-0}"
run() { nice -n "$niceness" "$@"; }
step() { echo "bench: $* ($(date -u +%H:%M:%S))"; }
rm -rf "$work"
mkdir -p "$work/frames" "$work/gbench" "$work/text"
uptime > "$work/load_before.txt"

step "1/9 Python environment"
venv="$here/.venv"
want="$(sha256sum "$here/requirements.txt" | cut -d' ' -f1)"
if [ ! -x "$venv/bin/python" ] || [ "$(cat "$venv/requirements.sha256" 2>/dev/null)" != "$want" ]; then
  /usr/bin/python3 -m venv "$venv"
  "$venv/bin/pip" install -q -r "$here/requirements.txt"
  echo "$want" > "$venv/requirements.sha256"
fi
py="$venv/bin/python"

step "2/9 comparison tools"
tools="$BINLOC_BUILD/bench_peers"
cmake -S "$BINLOC_ROOT/catkin_ws/src/binloc_core/bench/peers" -B "$tools" -DBINLOC_DEVEL="$BINLOC_DEVEL" >"$work/tools_cmake.log" \
  || { tail -n 20 "$work/tools_cmake.log"; exit 1; }
cmake --build "$tools" -j"${BINLOC_JOBS:-2}" >"$work/tools_build.log" || { tail -n 30 "$work/tools_build.log"; exit 1; }

step "3/9 test frames"
espeak-ng -w "$work/speech.wav" -f "$here/speech.txt"
for snr in 0 10 20; do
  run "$tools/binloc_render_frames" --source band --snr "$snr" --windows 12 --seed 1 --out "$work/frames/frames_band_snr$snr"
  run "$tools/binloc_render_frames" --source "$work/speech.wav" --snr "$snr" --windows 12 --seed 1 --out "$work/frames/frames_speech_snr$snr"
done

step "4/9 stage 1 and the peers"
run "$py" -W ignore::RuntimeWarning "$here/peers.py" --frames "$work/frames" --azimuth-cli "$(command -v binloc_azimuth)" \
  --out "$work/peers.json"

step "5/9 benchmark programs"
# Benchmark programs in the devel space, and those their module left in the build tree (one per name).
mapfile -t benches < <( { find "$BINLOC_DEVEL/lib" "$BINLOC_DEVEL/bin" -maxdepth 2 -type f -perm -u+x -name '*_bench'
  find "$BINLOC_BUILD" -path "$BINLOC_BUILD/bench_peers" -prune -o -path '*/CMakeFiles' -prune -o \
    -type f -perm -u+x -name '*_bench' -print; } 2>/dev/null | awk -F/ '!seen[$NF]++')
benches+=("$tools/stage1_scaling")
done_benches=0
for b in "${benches[@]}"; do
  name="$(basename "$b")"
  done_benches=$((done_benches + 1))
  # The command as a user types it: the devel and build folders by their env.sh variables.
  shown="${b/#$BINLOC_DEVEL/\$BINLOC_DEVEL}"
  echo "${shown/#$BINLOC_BUILD/\$BINLOC_BUILD}" > "$work/text/$name.cmd"
  # grep reads all of ldd's output: with -q its early exit can fail the pipeline (pipefail).
  if ldd "$b" 2>/dev/null | grep libbenchmark >/dev/null; then
    run timeout 600 "$BINLOC_ROOT/scripts/in_netns.sh" "$b" --benchmark_out="$work/gbench/$name.json" \
      --benchmark_out_format=json >"$work/text/$name.txt" 2>&1 || echo "exit $?" >>"$work/text/$name.txt"
  else
    run timeout 600 "$BINLOC_ROOT/scripts/in_netns.sh" "$b" >"$work/text/$name.txt" 2>&1 || echo "exit $?" >>"$work/text/$name.txt"
  fi
  echo "bench:   $name ($done_benches/${#benches[@]} programs, $(date -u +%H:%M:%S))"
done

step "6/9 whole system"
run "$py" "$here/system.py" --render-cli "$tools/binloc_render_frames" --core "$BINLOC_ROOT/catkin_ws/src/binloc_core" \
  --netns "$BINLOC_ROOT/scripts/in_netns.sh" --work "$work/system" --out "$work/system.json" \
  --component-loads "${BINLOC_BENCH_COMPONENT_LOADS:-none other}"

step "7/9 broad conditions (issue #18)"
run "$py" "$here/scenes/monte_carlo.py" --replay "$BINLOC_DEVEL/bin/binloc_replay" --seeds "${BINLOC_BENCH_SCENE_SEEDS:-20}" \
  --jobs "${BINLOC_JOBS:-2}" --nice 0 --work "$work/scenes" --json "$work/scenes.json" --md "$work/scenes.md" \
  --label "the build of $(git -C "$BINLOC_ROOT" rev-parse --short HEAD 2>/dev/null || echo 'this tree')" >/dev/null

step "8/9 the paper's condition: Monte Carlo of the strategies"
run "$py" "$BINLOC_ROOT/catkin_ws/src/binloc_core/scripts/binloc_eval.py" \
  --scenario "$BINLOC_ROOT/catkin_ws/src/binloc_core/scenarios/paper.yaml" --seeds "${BINLOC_BENCH_PAPER_SEEDS:-50}" \
  --jobs "${BINLOC_JOBS:-2}" --work "$work/paper" --figures "$BINLOC_ROOT/docs/figures" \
  --binary "$BINLOC_DEVEL/bin/binloc_sim" >"$work/paper_mc.md"

step "9/9 report"
uptime > "$work/load_after.txt"
"$py" "$here/report.py" --work "$work" --root "$BINLOC_ROOT" --niceness "$niceness" --out "$here/RESULTS.md"
step "done: bench/RESULTS.md"
