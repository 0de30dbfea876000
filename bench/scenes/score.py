#!/usr/bin/env python3
"""Scores one binloc_replay run (EST.csv) against the truth of its scene (truth.json).

  bench/.venv/bin/python bench/scenes/score.py --truth OUT/truth.json --est OUT/est.csv

prints one JSON object. Everything is in the head frame at the row's time, horizontal (the
filter's range is the horizontal range):
  az_err_deg        final azimuth error, |wrap(est - true)|; 180 when never initialised
  range_err_rel     final (|est| - |true|) / |true| (signed); -1 when never initialised
  front_back_ok     the final estimate on the true side of the interaural axis (x > 0 front)
  ttc_s             time to certainty: from when the entropy stays under CERTAINTY_NATS (None: never)
  confidently_wrong some row with entropy under CERTAINTY_NATS and the estimate more than 20 deg
                    off or on the wrong side of the interaural axis (for a source more than
                    10 deg off the axis, where front/back means something); first such time
  nees_mean         mean NEES of the moment-matched Gaussian over the last half of the run, for a
                    converged run (initialised over the whole last half and final error < 20 deg)
  drift_deg         (talker who falls silent) azimuth between the final estimate and the estimate
                    at talk_until_s carried into the final head frame by the head's motion
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motion import Trajectory  # noqa: E402

# binloc_eval.py's --certainty-entropy default (nats; e.g. standard deviations of 2 cm by 5.4 cm)
CERTAINTY_NATS = -4.0
WRONG_DEG = 20.0
AXIS_GUARD_DEG = 10.0


def wrap_deg(a):
    return (np.asarray(a) + 180.0) % 360.0 - 180.0


def read_est(path):
    cols = {k: [] for k in ("t", "x_head", "y_head", "cov_xx", "cov_xy", "cov_yy", "entropy", "x_world", "y_world")}
    with open(path) as f:
        for row in csv.DictReader(f):
            for k in cols:
                cols[k].append(float(row[k]) if row[k] != "" else math.nan)
    return {k: np.array(v) for k, v in cols.items()}


def score(truth, est):
    traj = Trajectory.from_dict(truth["trajectory"])
    src = truth["source_world"]
    t = est["t"]
    tx, ty = traj.in_head_frame(t, src)
    ex, ey = est["x_head"], est["y_head"]
    init = np.isfinite(ex)
    true_az = np.degrees(np.arctan2(ty, tx))
    est_az = np.degrees(np.arctan2(ey, ex))
    az_err = np.abs(wrap_deg(est_az - true_az))
    off_axis = np.abs(np.abs(true_az) - 90.0) > AXIS_GUARD_DEG
    wrong_side = off_axis & (np.sign(ex) != np.sign(tx))
    h = est["entropy"]
    certain = init & (h < CERTAINTY_NATS)
    cw = certain & ((az_err > WRONG_DEG) | wrong_side)
    duration = truth["duration_s"]
    out = {"condition": truth["condition"], "seed": truth["seed"], "initialised": bool(init[-1])}
    if init[-1]:
        out["az_err_deg"] = float(az_err[-1])
        out["range_err_rel"] = float((math.hypot(ex[-1], ey[-1]) - math.hypot(tx[-1], ty[-1])) / math.hypot(tx[-1], ty[-1]))
        out["front_back_ok"] = bool(np.sign(ex[-1]) == np.sign(tx[-1]))
    else:
        out.update(az_err_deg=180.0, range_err_rel=-1.0, front_back_ok=False)
    bad = ~certain
    out["ttc_s"] = None if bad[-1] else float(t[0] if not bad.any() else t[np.nonzero(bad)[0][-1] + 1])
    out["confidently_wrong"] = bool(cw.any())
    out["confidently_wrong_from_s"] = float(t[np.argmax(cw)]) if cw.any() else None
    out["final_entropy"] = float(h[-1]) if init[-1] else None
    half = t >= duration / 2
    out["nees_mean"] = None
    if init[half].all() and out["az_err_deg"] < WRONG_DEG:
        e = np.stack([tx - ex, ty - ey], axis=-1)[half]
        c = np.stack([np.stack([est["cov_xx"], est["cov_xy"]], -1), np.stack([est["cov_xy"], est["cov_yy"]], -1)],
                     -2)[half]
        out["nees_mean"] = float(np.mean(np.einsum("ki,kij,kj->k", e, np.linalg.inv(c), e)))
    if truth.get("talk_until_s") is not None:
        k = int(np.argmin(np.abs(t - truth["talk_until_s"])))
        if init[k] and init[-1]:
            # the world estimate at talk_until_s seen from the final head pose
            wx, wy = traj.in_head_frame(t[-1], (est["x_world"][k], est["y_world"][k]))
            out["drift_deg"] = float(abs(wrap_deg(est_az[-1] - math.degrees(math.atan2(wy, wx)))))
            out["az_err_at_silence_deg"] = float(az_err[k])
        else:
            out["drift_deg"] = None
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--truth", required=True)
    ap.add_argument("--est", required=True)
    a = ap.parse_args()
    with open(a.truth) as f:
        truth = json.load(f)
    print(json.dumps(score(truth, read_est(a.est))))


if __name__ == "__main__":
    main()
