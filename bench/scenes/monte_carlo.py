#!/usr/bin/env python3
"""Broad-condition Monte Carlo of binloc (issue #18): render every condition x seed
(bench/scenes/scene.py), run binloc_replay on it, score it (score.py), and write a markdown table
(median and 90th percentile per condition) and a JSON of every run.

  bench/.venv/bin/python bench/scenes/monte_carlo.py --replay catkin_ws/devel/bin/binloc_replay \
      --seeds 20 --jobs 2 --work bench/work/scenes --json bench/work/scenes.json --md bench/work/scenes.md
  ... --conditions paper,elev_up20 --seeds 5         (a quick check of some conditions)

Rendered scenes are kept in --cache (default bench/.scenes_cache, git-ignored; about 5 MB per
scene, with the espeak-ng voices and the head SOFA files) and reused by later runs, with any
binloc_replay: rendering is most of the cost, so a second binary is scored on the same scenes in
a fraction of the time. Several users may share one cache (scenes are written atomically). --params FILE.yaml is
handed to binloc_replay. A progress line per run goes to stderr.
"""
import argparse
import concurrent.futures
import json
import math
import os
import shutil
import subprocess
import sys
import time

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import conditions  # noqa: E402
import score  # noqa: E402

RENDER_VERSION = "2"  # bump when the renderer's output changes: cached scenes are re-rendered


def scene_dir(cache, name, seed):
    return os.path.join(cache, "rendered", "v" + RENDER_VERSION, name, "seed%03d" % seed)


def run_one(name, seed, replay, cache, work, params, reuse):
    import scene  # imported in the worker: each process keeps its own HRIR sets
    sd = scene_dir(cache, name, seed)
    truth_path = os.path.join(sd, "truth.json")
    t0 = time.time()
    if not os.path.exists(truth_path):
        tmp = sd + ".tmp%d" % os.getpid()
        scene.render_scene(name, seed, tmp, cache)
        try:
            os.replace(tmp, sd)
        except OSError:  # another user rendered it meanwhile
            shutil.rmtree(tmp)
    t_render = time.time() - t0
    with open(truth_path) as f:
        truth = json.load(f)
    out = os.path.join(work, name, "seed%03d" % seed)
    os.makedirs(out, exist_ok=True)
    est = os.path.join(out, "est.csv")
    cmd = [replay, "--wav", os.path.join(sd, "scene.wav"), "--trajectory", os.path.join(sd, "traj.csv"), "--out", est]
    if truth["replay_hrtf"]:
        cmd += ["--hrtf", truth["replay_hrtf"]]
    if params:
        cmd += ["--params", params]
    log = est[:-4] + ".log"
    if reuse and os.path.exists(est) and os.path.getmtime(est) > max(os.path.getmtime(replay), os.path.getmtime(truth_path)):
        stderr = open(log).read() if os.path.exists(log) else ""
    else:
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise RuntimeError("%s failed: %s" % (" ".join(cmd), proc.stderr.strip()))
        stderr = proc.stderr
        with open(log, "w") as fh:
            fh.write(stderr)
    result = score.score(truth, score.read_est(est))
    result["replay_summary"] = stderr.strip().splitlines()[-1] if stderr.strip() else ""
    result["render_s"], result["total_s"] = t_render, time.time() - t0
    return result


def pct(values, q):
    v = [x for x in values if x is not None and math.isfinite(x)]
    return float(np.percentile(v, q)) if v else None


def summarise(runs):
    """Statistics per condition, in CONDITIONS order."""
    stats = {}
    for name in conditions.CONDITIONS:
        rs = [r for r in runs if r["condition"] == name]
        if not rs:
            continue
        duration = conditions.condition(name)["duration_s"]
        az = [r["az_err_deg"] for r in rs]
        rng = [100 * abs(r["range_err_rel"]) for r in rs]
        ttc = [r["ttc_s"] if r["ttc_s"] is not None else duration for r in rs]
        nees = [r["nees_mean"] for r in rs if r["nees_mean"] is not None]
        s = {"n": len(rs), "az_median": pct(az, 50), "az_p90": pct(az, 90), "range_pct_median": pct(rng, 50),
             "range_pct_p90": pct(rng, 90), "range_signed_pct_median": pct([100 * r["range_err_rel"] for r in rs], 50),
             "front_back_rate": float(np.mean([r["front_back_ok"] for r in rs])),
             "ttc_median": pct(ttc, 50), "ttc_reached": float(np.mean([r["ttc_s"] is not None for r in rs])),
             "confidently_wrong": int(sum(r["confidently_wrong"] for r in rs)),
             "az_over_20": int(sum(a > score.WRONG_DEG for a in az)),
             "nees_n": len(nees), "nees_median": pct(nees, 50), "nees_p90": pct(nees, 90)}
        drift = [r.get("drift_deg") for r in rs if "drift_deg" in r]
        if drift:
            s["drift_median"], s["drift_p90"] = pct(drift, 50), pct(drift, 90)
        stats[name] = s
    return stats


def f(v, d=2):
    return "n/a" if v is None else f"{v:.{d}f}"


def table(stats):
    lines = ["| condition | runs | azimuth err median / p90 (deg) | range err median / p90 (%%) | range err signed "
             "median (%%) | front/back | runs > 20 deg | time to h < %g median (s) [reached] | confidently wrong | "
             "NEES median / p90 [converged runs] | notes |" % score.CERTAINTY_NATS,
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, s in stats.items():
        note = ""
        if "drift_median" in s:
            note = "drift after the talker stops: median %s / p90 %s deg" % (f(s["drift_median"]), f(s["drift_p90"]))
        lines.append("| %s | %d | %s / %s | %s / %s | %s | %.0f%% | %d | %s [%.0f%%] | %d | %s / %s [%d] | %s |" % (
            name, s["n"], f(s["az_median"]), f(s["az_p90"]), f(s["range_pct_median"], 1), f(s["range_pct_p90"], 1),
            f(s["range_signed_pct_median"], 1), 100 * s["front_back_rate"], s["az_over_20"], f(s["ttc_median"]),
            100 * s["ttc_reached"], s["confidently_wrong"], f(s["nees_median"]), f(s["nees_p90"]), s["nees_n"], note))
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--replay", required=True, help="the binloc_replay binary to score")
    ap.add_argument("--conditions", default="all", help="comma-separated names (default all): " +
                    ", ".join(conditions.CONDITIONS))
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--nice", type=int, default=10, help="niceness of the workers")
    ap.add_argument("--params", default=None, help="a parameter file for binloc_replay --params")
    ap.add_argument("--cache", default=None, help="rendered scenes, voices, heads (default bench/.scenes_cache)")
    ap.add_argument("--work", default="/tmp/binloc_scenes", help="binloc_replay outputs")
    ap.add_argument("--reuse", action="store_true", help="score the EST.csv files already in --work that are newer "
                    "than the binary and the scene, without running binloc_replay again (same --params assumed)")
    ap.add_argument("--label", default="", help="what the binary is (e.g. the commit it was built from), for the report")
    ap.add_argument("--json", default=None, help="every run and the statistics")
    ap.add_argument("--md", default=None, help="the markdown table")
    a = ap.parse_args(argv)
    names = list(conditions.CONDITIONS) if a.conditions == "all" else [c for c in a.conditions.split(",") if c]
    for n in names:
        conditions.condition(n)  # unknown names fail here
    replay = os.path.abspath(a.replay)
    import scene
    cache = os.path.abspath(a.cache or scene.DEFAULT_CACHE)
    if not os.access(replay, os.X_OK):
        ap.error(f"{a.replay}: not an executable binloc_replay (build it: scripts/build.sh binloc_replay_cli)")
    jobs = [(n, s) for s in range(a.first_seed, a.first_seed + a.seeds) for n in names]
    runs, t0 = [], time.time()
    with concurrent.futures.ProcessPoolExecutor(max_workers=a.jobs, initializer=os.nice, initargs=(a.nice,)) as pool:
        futures = {pool.submit(run_one, n, s, replay, cache, a.work, a.params, a.reuse): (n, s) for n, s in jobs}
        for fut in concurrent.futures.as_completed(futures):
            n, s = futures[fut]
            r = fut.result()
            runs.append(r)
            el = time.time() - t0
            sys.stderr.write("scenes: %d/%d  %s seed %d: az %.2f deg, range %+.1f%%, %s%s  (%.0f s, ~%.0f s left)\n" % (
                len(runs), len(jobs), n, s, r["az_err_deg"], 100 * r["range_err_rel"],
                "front/back ok" if r["front_back_ok"] else "front/back WRONG",
                ", CONFIDENTLY WRONG" if r["confidently_wrong"] else "", el, el / len(runs) * (len(jobs) - len(runs))))
    runs.sort(key=lambda r: (names.index(r["condition"]), r["seed"]))
    stats = summarise(runs)
    md = table(stats)
    sys.stdout.write(md)
    command = "bench/.venv/bin/python bench/scenes/monte_carlo.py --replay %s --conditions %s --seeds %d --first-seed %d" % (
        a.replay, a.conditions, a.seeds, a.first_seed) + (" --params %s" % a.params if a.params else "")
    if a.md:
        with open(a.md, "w") as fh:
            fh.write(md)
    if a.json:
        with open(a.json, "w") as fh:
            json.dump({"command": command, "replay": replay, "label": a.label, "seeds": a.seeds, "first_seed": a.first_seed,
                       "render_version": RENDER_VERSION, "certainty_nats": score.CERTAINTY_NATS,
                       "conditions": {n: conditions.condition(n) for n in names}, "stats": stats, "runs": runs},
                      fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
