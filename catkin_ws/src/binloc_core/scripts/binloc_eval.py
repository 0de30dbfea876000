#!/usr/bin/env python3
"""Monte Carlo evaluation of the motion strategies with the closed-loop simulator binloc_sim.

Runs binloc_sim over seeds x strategies in parallel processes, then prints a table per strategy
(median and 90th percentile of the final azimuth and range errors, front/back success rate, time
to certainty, steady-state entropy) and writes two PNGs in the manner of the seed paper's
Figure 2: the mean entropy against time per strategy (2(d)) and one run's trajectory with the
99% ellipses of the hypotheses (2(a)-(c)).

  binloc_eval.py --scenario scenarios/paper.yaml --seeds 50 --jobs 2 --work /tmp/eval \
      --figures docs/figures

Runs already present in --work (RUN.csv and its .json summary) are reused, so an interrupted
evaluation resumes. Time to certainty: the first time after which the entropy of the
moment-matched posterior stays under --certainty-entropy; runs that never get there count as
the run's duration (censored) and are reported apart. Steady-state entropy: mean entropy over
the last --steady-window seconds of each run.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np
import tqdm

STRATEGIES = ["static", "rotation", "circular", "info_gradient", "info_horizon"]
CHI2_2DOF_99 = 9.210340371976182  # 99% quantile of chi-square with 2 degrees of freedom


def run_one(binary, scenario, strategy, seed, work, hypotheses=False):
    """Runs binloc_sim once (or reuses its outputs); returns (summary dict, run csv path)."""
    stem = os.path.join(work, "%s_%d" % (strategy, seed))
    csv_path, json_path = stem + ".csv", stem + ".json"
    hyp_path = stem + ".hyp.csv"
    if os.path.exists(json_path) and os.path.exists(csv_path) and (not hypotheses or os.path.exists(hyp_path)):
        with open(json_path) as f:
            return json.load(f), csv_path
    cmd = [binary, "--scenario", scenario, "--strategy", strategy, "--seed", str(seed), "--out", csv_path]
    if hypotheses:
        cmd += ["--hypotheses", hyp_path]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError("%s failed: %s" % (" ".join(cmd), proc.stderr.strip()))
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    with open(json_path, "w") as f:
        json.dump(summary, f)
    return summary, csv_path


def read_run(csv_path):
    """Columns t and entropy of a RUN.csv as float arrays (NaN before initialisation)."""
    t, h = [], []
    with open(csv_path) as f:
        for row in csv.DictReader(f):
            t.append(float(row["t"]))
            h.append(float(row["entropy"]) if row["entropy"] else math.nan)
    return np.array(t), np.array(h)


def time_to_certainty(t, entropy, threshold):
    """First time from which the entropy stays below threshold; None if it never does."""
    bad = ~(entropy < threshold)  # NaN (not initialised) counts as uncertain
    if bad[-1]:
        return None
    idx = np.nonzero(bad)[0]
    return float(t[0]) if len(idx) == 0 else float(t[idx[-1] + 1])


def steady_entropy(t, entropy, window):
    sel = t >= t[-1] - window
    return float(np.nanmean(entropy[sel]))


def percentile(values, q):
    v = np.asarray([x for x in values if x is not None and math.isfinite(x)], dtype=float)
    return float(np.percentile(v, q)) if len(v) else math.nan


def evaluate(results, threshold, window):
    """Per strategy: the table's statistics, and the per-seed series for the figures."""
    stats = {}
    for strategy, runs in results.items():
        az, rng_rel, rng_m, fb, ttc, ss, rtf, series = [], [], [], [], [], [], [], []
        for seed, (summary, csv_path) in sorted(runs.items()):
            t, h = read_run(csv_path)
            az.append(summary["final_azimuth_error_deg"])
            rng_rel.append(summary["final_range_error_rel"])
            rng_m.append(summary["final_range_error_m"])
            fb.append(bool(summary["front_back_correct"]))
            ttc.append(time_to_certainty(t, h, threshold))
            ss.append(steady_entropy(t, h, window))
            rtf.append((summary["duration_s"] / summary["loop_time_s"], summary["realtime_factor"]))
            series.append((seed, t, h, ttc[-1]))
        duration = max(s[1][-1] for s in series)
        censored = [x if x is not None else duration for x in ttc]
        stats[strategy] = {
            "n": len(az),
            "az_median": percentile(az, 50), "az_p90": percentile(az, 90),
            "range_rel_median": percentile(rng_rel, 50), "range_rel_p90": percentile(rng_rel, 90),
            "range_m_median": percentile(rng_m, 50), "range_m_p90": percentile(rng_m, 90),
            "front_back_rate": float(np.mean(fb)),
            "ttc_median": float(np.median(censored)), "ttc_reached": sum(x is not None for x in ttc) / len(ttc),
            "ttc_by_seed": dict((s[0], s[3] if s[3] is not None else duration) for s in series),
            "steady_median": float(np.median(ss)), "steady_mean": float(np.mean(ss)),
            "realtime_loop_median": float(np.median([x[0] for x in rtf])),
            "realtime_whole_median": float(np.median([x[1] for x in rtf])),
            "series": series,
        }
    return stats


def print_table(stats, threshold, out=sys.stdout):
    out.write("| strategy | runs | azimuth err median / p90 (deg) | range err median / p90 (%%) | "
              "range err median / p90 (m) | front/back correct | time to h<%.1f median (s) [reached] | "
              "steady-state entropy median (nats) | realtime x, loop / whole process |\n" % threshold)
    out.write("|---|---|---|---|---|---|---|---|---|\n")
    for strategy, s in stats.items():
        out.write("| %s | %d | %.2f / %.2f | %.1f / %.1f | %.3f / %.3f | %.1f%% | %.2f [%.0f%%] | %.2f | %.0f / %.1f |\n" % (
            strategy, s["n"], s["az_median"], s["az_p90"], 100 * s["range_rel_median"], 100 * s["range_rel_p90"],
            s["range_m_median"], s["range_m_p90"], 100 * s["front_back_rate"], s["ttc_median"],
            100 * s["ttc_reached"], s["steady_median"], s["realtime_loop_median"],
            s["realtime_whole_median"]))


def print_comparisons(stats, out=sys.stdout):
    if "info_gradient" in stats:
        g = stats["info_gradient"]["steady_median"]
        for other in ("rotation", "circular", "static"):
            if other in stats:
                out.write("steady-state entropy: info_gradient %.2f vs %s %.2f nats (margin %.2f nats)\n" % (
                    g, other, stats[other]["steady_median"], stats[other]["steady_median"] - g))
    if "info_gradient" in stats and "info_horizon" in stats:
        a, b = stats["info_horizon"]["ttc_by_seed"], stats["info_gradient"]["ttc_by_seed"]
        ratios = [a[s] / b[s] for s in a if s in b and b[s] > 0]
        if ratios:
            out.write("time to certainty, info_horizon / info_gradient per seed: median ratio %.2f "
                      "(%d seeds; p25 %.2f, p75 %.2f; horizon sooner in %.0f%% of seeds)\n" % (
                          np.median(ratios), len(ratios), np.percentile(ratios, 25), np.percentile(ratios, 75),
                          100 * np.mean([r < 1 for r in ratios])))


def plot_entropy(stats, threshold, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"static": "grey", "rotation": "red", "circular": "green", "info_gradient": "blue",
               "info_horizon": "purple"}
    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=100)
    for strategy, s in stats.items():
        t = s["series"][0][1]
        n = min(len(x[2]) for x in s["series"])
        h = np.vstack([x[2][:n] for x in s["series"]])
        with np.errstate(all="ignore"):
            mean = np.nanmean(h, axis=0)
        ax.plot(t[:n], mean, color=colours.get(strategy), label="%s (%d runs)" % (strategy, s["n"]))
    ax.axhline(threshold, color="k", linestyle=":", linewidth=0.8, label="certainty threshold")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("entropy of the moment-matched posterior (nats)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def ellipse(mean, cov, n=60):
    vals, vecs = np.linalg.eigh(cov)
    vals = np.maximum(vals, 0.0)
    a = np.linspace(0, 2 * np.pi, n)
    circle = np.vstack([np.cos(a), np.sin(a)])
    pts = vecs @ (np.sqrt(CHI2_2DOF_99 * vals)[:, None] * circle)
    return mean[0] + pts[0], mean[1] + pts[1]


def plot_trajectory(run_csv, hyp_csv, source_world, path, title, times):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    with open(run_csv) as f:
        rows = list(csv.DictReader(f))
    hyps = {}
    with open(hyp_csv) as f:
        for r in csv.DictReader(f):
            hyps.setdefault(float(r["t"]), []).append(r)
    t_run = np.array([float(r["t"]) for r in rows])
    hx = np.array([float(r["head_x"]) for r in rows])
    hy = np.array([float(r["head_y"]) for r in rows])
    yaw = np.array([float(r["head_yaw"]) for r in rows])
    fig, axes = plt.subplots(1, len(times), figsize=(4.2 * len(times), 4.4), dpi=100)
    hyp_times = np.array(sorted(hyps))
    for ax, want in zip(axes, times):
        tk = hyp_times[np.argmin(np.abs(hyp_times - want))] if len(hyp_times) else want
        k = int(np.argmin(np.abs(t_run - tk)))
        ax.plot(hx[:k + 1], hy[:k + 1], color="tab:blue", linewidth=1, label="head path")
        # Head: a circle with its boresight, and the ears (left +y) as two dots.
        c, s = math.cos(yaw[k]), math.sin(yaw[k])
        ax.add_patch(plt.Circle((hx[k], hy[k]), 0.09, fill=False, color="tab:blue"))
        ax.plot([hx[k], hx[k] + 0.3 * c], [hy[k], hy[k] + 0.3 * s], color="tab:blue")
        ax.plot([hx[k] - 0.09 * s, hx[k] + 0.09 * s], [hy[k] + 0.09 * c, hy[k] - 0.09 * c], "o", color="tab:blue",
                markersize=3)
        shown = 0
        for r in hyps.get(tk, []):
            w = float(r["weight"])
            if w < 1e-3:
                continue
            mean = np.array([float(r["x_world"]), float(r["y_world"])])
            cov = np.array([[float(r["cov_xx"]), float(r["cov_xy"])], [float(r["cov_xy"]), float(r["cov_yy"])]])
            ex, ey = ellipse(mean, cov)
            ax.plot(ex, ey, color="navy", linewidth=0.5 + 1.5 * min(1.0, 3 * w), alpha=0.4 + 0.6 * min(1.0, 3 * w))
            shown += 1
        ax.plot(source_world[0], source_world[1], "s", color="red", markersize=7, label="source")
        if rows[k]["x_world"]:
            ax.plot(float(rows[k]["x_world"]), float(rows[k]["y_world"]), "+", color="black", markersize=9,
                    label="estimate (moment-matched)")
        ax.set_title("t = %.1f s (%d hypotheses)" % (tk, shown), fontsize=10)
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
        # Frame the head's path and the source; long early ellipses run off the edges.
        cx, cy = (min(hx.min(), source_world[0]) + max(hx.max(), source_world[0])) / 2, \
            (min(hy.min(), source_world[1]) + max(hy.max(), source_world[1])) / 2
        half = max(hx.max() - hx.min(), hy.max() - hy.min(), abs(source_world[0] - hx[0]),
                   abs(source_world[1] - hy[0])) / 2 + 1.0
        ax.set_xlim(cx - half, cx + half)
        ax.set_ylim(cy - half, cy + half)
        ax.set_xlabel("x (m)")
    axes[0].set_ylabel("y (m)")
    axes[0].legend(fontsize=8, loc="lower left")
    fig.suptitle(title, fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--scenario", required=True)
    p.add_argument("--strategies", default=",".join(STRATEGIES))
    p.add_argument("--seeds", type=int, default=50, help="seeds per strategy")
    p.add_argument("--first-seed", type=int, default=1)
    p.add_argument("--jobs", type=int, default=2, help="parallel binloc_sim processes")
    p.add_argument("--work", default="/tmp/binloc_eval", help="folder for the runs")
    p.add_argument("--figures", default=None, help="folder for the PNGs (none: no figures)")
    p.add_argument("--certainty-entropy", type=float, default=-4.0,
                   help="nats; -4 is e.g. standard deviations of 2 cm by 5.4 cm")
    p.add_argument("--steady-window", type=float, default=5.0, help="s, end of run averaged")
    p.add_argument("--trajectory", default="info_gradient:1", help="STRATEGY:SEED of the trajectory figure")
    p.add_argument("--binary", default=shutil.which("binloc_sim") or "binloc_sim")
    args = p.parse_args(argv)

    strategies = [s for s in args.strategies.split(",") if s]
    unknown = [s for s in strategies if s not in STRATEGIES]
    if unknown:
        p.error("unknown strategies %s (expected some of %s)" % (unknown, ",".join(STRATEGIES)))
    if not os.path.exists(args.scenario):
        p.error("no scenario file %s" % args.scenario)
    if not (shutil.which(args.binary) or os.path.exists(args.binary)):
        p.error("binloc_sim not found (%s): source the workspace or pass --binary" % args.binary)
    os.makedirs(args.work, exist_ok=True)
    traj_strategy, traj_seed = args.trajectory.split(":")
    traj_seed = int(traj_seed)

    jobs = [(s, seed) for seed in range(args.first_seed, args.first_seed + args.seeds) for s in strategies]
    results = {s: {} for s in strategies}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(run_one, args.binary, args.scenario, s, seed, args.work,
                               s == traj_strategy and seed == traj_seed): (s, seed) for s, seed in jobs}
        # Progress on stderr (tqdm: runs done, rate, time left); a log file gets its final line.
        with tqdm.tqdm(total=len(jobs), desc="binloc_eval", unit="run", file=sys.stderr,
                       mininterval=1.0) as progress:
            for fut in concurrent.futures.as_completed(futures):
                s, seed = futures[fut]
                results[s][seed] = fut.result()
                progress.update(1)

    stats = evaluate(results, args.certainty_entropy, args.steady_window)
    print_table(stats, args.certainty_entropy)
    print_comparisons(stats)
    if args.figures:
        os.makedirs(args.figures, exist_ok=True)
        name = os.path.splitext(os.path.basename(args.scenario))[0]
        plot_entropy(stats, args.certainty_entropy, os.path.join(args.figures, "%s_entropy.png" % name),
                     "Mean entropy vs time, %s scenario, %d seeds" % (name, args.seeds))
        if traj_strategy in results and traj_seed in results[traj_strategy]:
            summary, run_csv = results[traj_strategy][traj_seed]
            hyp_csv = run_csv[:-4] + ".hyp.csv"
            plot_trajectory(run_csv, hyp_csv, source_from(run_csv),
                            os.path.join(args.figures, "%s_trajectory_%s_%d.png" % (name, traj_strategy, traj_seed)),
                            "%s, seed %d: head path, source (red), 99%% ellipses of the hypotheses" % (
                                traj_strategy, traj_seed), [0.3, 2.0, summary["duration_s"]])
    return 0


def source_from(run_csv):
    """The source in the world from the first row (head pose and the source in the head frame)."""
    with open(run_csv) as f:
        r = next(csv.DictReader(f))
    x, y, yaw = float(r["head_x"]), float(r["head_y"]), float(r["head_yaw"])
    sx, sy = float(r["source_x_head"]), float(r["source_y_head"])
    return (x + math.cos(yaw) * sx - math.sin(yaw) * sy, y + math.sin(yaw) * sx + math.cos(yaw) * sy)


if __name__ == "__main__":
    sys.exit(main())
