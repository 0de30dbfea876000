#!/usr/bin/env python3
"""Plots of a binloc run in the manner of the seed paper's Figure 2: the head's path with the 99%
ellipses of the posterior's hypotheses (those of every track) at three times (2(a)-(c)), and
the entropy of the moment-matched posterior (with several tracks, the least certain one's)
against time (2(d)); prints each track's final estimate against the truth.

  binloc_plot.py --bag RUN.bag --out DIR            # sim.launch / robot bag: hypotheses from
                                                    # /binloc/posterior, head pose from tf
  binloc_plot.py --csv EST.csv [--trajectory TRAJ.csv] [--source X Y] --out DIR
                                                    # binloc_replay output: moment-matched only

Writes DIR/NAME_trajectory.png and DIR/NAME_entropy.png (NAME: the input's stem). Exits 1 with a
one-line reason on a missing or malformed input."""
import argparse
import csv
import math
import os
import sys

import numpy as np
import rosbag
import rospkg

# The 99% ellipse of a 2-D Gaussian is binloc_eval's (the strategies' Monte Carlo evaluation).
sys.path.insert(0, os.path.join(rospkg.RosPack().get_path('binloc_core'), 'scripts'))
from binloc_eval import ellipse  # noqa: E402


class Frame:
    """One filter step: t (s from the run's start), head (x, y, yaw) in the world or None, the
    hypotheses [(weight, mean (2,), cov (2, 2))] of the initialised tracks in the world, the
    entropy, the truth in the world."""

    def __init__(self, t, head, hypotheses, entropy, truth):
        self.t, self.head, self.hypotheses, self.entropy, self.truth = t, head, hypotheses, entropy, truth


def to_world(head, mean, cov):
    c, s = math.cos(head[2]), math.sin(head[2])
    r = np.array([[c, -s], [s, c]])
    return r @ np.asarray(mean) + np.array(head[:2]), r @ cov @ r.T


def frames_from_bag(path):
    from binloc_system.bag import Run
    from binloc_system.score import describe, score
    run = Run(path)
    if not run.posteriors:
        raise ValueError('%s has no /binloc/posterior messages (record it, or replay the bag through the '
                         'component with launch/replay.launch)' % path)
    t0 = run.posteriors[0][0]
    frames = []
    for (t, p), head in zip(run.posteriors, run.head):
        live = [k for k in p.tracks if k.initialised]
        hyps = []
        if head is not None:
            for h in (h for k in live for h in k.hypotheses):
                m, c = to_world(head, h.mean, np.array(h.covariance).reshape(2, 2))
                hyps.append((h.weight, m, c))
        # the least certain track's entropy: the one a Localize goal waits for
        frames.append(Frame(t - t0, head, hyps, max(k.entropy for k in live) if live else float('nan'),
                            run.source_in('odom', t)))
    t, last = run.posteriors[-1]
    truth = run.truth_at(t)
    summaries = []
    for k in (k for k in last.tracks if k.initialised):
        if truth is not None:
            line = describe(score(k.mean, truth), k.entropy, k.front_back_resolved)
        else:
            line = 'azimuth %.1f deg, range %.2f m, entropy %.2f nats (no ground truth in the bag)' % (
                math.degrees(k.azimuth), k.range, k.entropy)
        summaries.append('(track %d): %s' % (k.id, line))
    return frames, summaries


def read_csv(path, columns):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows or any(c not in rows[0] for c in columns):
        raise ValueError('%s: expected a header with %s' % (path, ','.join(columns)))
    return rows


def frames_from_csv(path, trajectory, source):
    rows = read_csv(path, ['t', 'x_head', 'y_head', 'cov_xx', 'cov_xy', 'cov_yy', 'entropy', 'x_world', 'y_world'])
    poses = None
    if trajectory:
        traj = read_csv(trajectory, ['t', 'x', 'y', 'yaw'])
        poses = np.array([[float(r[k]) for k in ('t', 'x', 'y', 'yaw')] for r in traj])
        poses[:, 3] = np.unwrap(poses[:, 3])
    frames = []
    for r in rows:
        t = float(r['t'])
        head = None
        if poses is not None:
            head = tuple(np.interp(t, poses[:, 0], poses[:, k]) for k in (1, 2, 3))
        hyps = []
        if r['entropy'] != '' and head is not None:
            cov = np.array([[float(r['cov_xx']), float(r['cov_xy'])], [float(r['cov_xy']), float(r['cov_yy'])]])
            hyps.append((1.0,) + to_world(head, (float(r['x_head']), float(r['y_head'])), cov))
        elif r['x_world'] != '':
            hyps.append((1.0, np.array([float(r['x_world']), float(r['y_world'])]), None))
        frames.append(Frame(t, head, hyps, float(r['entropy']) if r['entropy'] != '' else float('nan'), source))
    return frames, []


def plot_trajectory(frames, path, title):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    live = [i for i, f in enumerate(frames) if f.hypotheses]
    if not live:
        raise ValueError('the filter never initialised: nothing to draw')
    # as in the paper's Figure 2: just after initialisation, a little later, at the end
    t_first = frames[live[0]].t
    picks = [live[0], next((i for i in live if frames[i].t >= t_first + 2.0), live[-1]), live[-1]]
    heads = np.array([f.head for f in frames if f.head is not None])
    points = [m for f in frames for _, m, _ in f.hypotheses[:1]] + [f.truth for f in frames if f.truth]
    if len(heads):
        points += list(heads[:, :2])
    points = np.array(points)
    centre = (points.min(axis=0) + points.max(axis=0)) / 2
    half = max(np.ptp(points[:, 0]), np.ptp(points[:, 1])) / 2 + 0.7
    fig, axes = plt.subplots(1, 3, figsize=(12.6, 4.8), dpi=100)
    for ax, i in zip(axes, picks):
        f = frames[i]
        past = np.array([g.head for g in frames[:i + 1] if g.head is not None])
        if len(past):
            ax.plot(past[:, 0], past[:, 1], color='tab:blue', linewidth=1, label='head path')
        if f.head is not None:
            x, y, yaw = f.head
            c, s = math.cos(yaw), math.sin(yaw)
            ax.add_patch(plt.Circle((x, y), 0.09, fill=False, color='tab:blue'))
            ax.plot([x, x + 0.3 * c], [y, y + 0.3 * s], color='tab:blue')
            ax.plot([x - 0.09 * s, x + 0.09 * s], [y + 0.09 * c, y - 0.09 * c], 'o', color='tab:orange', markersize=3)
        wmax = max(w for w, _, _ in f.hypotheses)
        for w, m, cov in f.hypotheses:
            if cov is None:
                ax.plot(m[0], m[1], '.', color='green')
                continue
            ex, ey = ellipse(m, cov)
            ax.fill(ex, ey, color='green', alpha=0.1 + 0.6 * w / wmax, linewidth=0)
            ax.plot(ex, ey, color='darkgreen', linewidth=0.6, alpha=0.3 + 0.7 * w / wmax)
        best = max(f.hypotheses, key=lambda h: h[0])
        ax.plot(best[1][0], best[1][1], 'x', color='darkgreen', markersize=7, label='heaviest hypothesis')
        if f.truth is not None:
            ax.plot(f.truth[0], f.truth[1], '*', color='red', markersize=11, label='true source')
        ax.set_title('t = %.1f s, %d hypotheses, h = %.2f nats' % (f.t, len(f.hypotheses), f.entropy), fontsize=10)
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_aspect('equal')
        ax.grid(alpha=0.3)
        ax.set_xlabel('x (m)')
    axes[0].set_ylabel('y (m)')
    axes[0].legend(fontsize=8, loc='lower left')
    fig.suptitle(title + ': head path, 99% ellipses of the hypotheses (shade: weight), true source', fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    fig.savefig(path)
    plt.close(fig)


def plot_entropy(frames, path, title):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=100)
    ax.plot([f.t for f in frames], [f.entropy for f in frames], color='tab:blue')
    ax.set_xlabel('time (s)')
    ax.set_ylabel('entropy of the moment-matched posterior (nats)')
    ax.set_title(title)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument('--bag', help='a bag with /binloc/posterior and tf (e.g. recorded by sim.launch)')
    src.add_argument('--csv', help='an EST.csv of binloc_replay')
    p.add_argument('--trajectory', help='with --csv: the TRAJ.csv of the head poses (t,x,y,yaw)')
    p.add_argument('--source', nargs=2, type=float, metavar=('X', 'Y'), help='with --csv: the true source (world)')
    p.add_argument('--out', required=True, help='folder for the PNGs')
    args = p.parse_args(argv)
    path = args.bag or args.csv
    try:
        if not os.path.isfile(path):
            raise ValueError('no such file %s' % path)
        if args.bag:
            frames, summaries = frames_from_bag(path)
        else:
            frames, summaries = frames_from_csv(path, args.trajectory, tuple(args.source) if args.source else None)
        os.makedirs(args.out, exist_ok=True)
        name = os.path.splitext(os.path.basename(path))[0]
        outputs = [os.path.join(args.out, name + '_trajectory.png'), os.path.join(args.out, name + '_entropy.png')]
        plot_trajectory(frames, outputs[0], name)
        plot_entropy(frames, outputs[1], '%s: entropy against time' % name)
    except (ValueError, KeyError, OSError, rosbag.ROSBagException) as e:  # bad input: its reason, no traceback
        sys.stderr.write('binloc_plot: %s: %s\n' % (path, e))
        return 1
    for summary in summaries:
        print('final estimate %s' % summary)
    print('plots: %s' % ' '.join(outputs))
    return 0


if __name__ == '__main__':
    sys.exit(main())
