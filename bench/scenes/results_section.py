#!/usr/bin/env python3
"""The "Broad conditions (issue #18)" section of bench/RESULTS.md, from monte_carlo.py's JSON.

bench/report.py calls section() when make bench writes RESULTS.md; on its own,

  bench/.venv/bin/python bench/scenes/results_section.py --json bench/work/scenes.json --splice bench/RESULTS.md

replaces that section of an existing RESULTS.md (or inserts it before the appendix) and leaves
every other section as it is.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import monte_carlo  # noqa: E402

TITLE = "## 5. Broad conditions (issue #18)"
NEES_BAND = (0.0506, 7.378)  # 2.5% and 97.5% quantiles of chi-square with 2 degrees of freedom


def _cond(stats, names):
    return [stats[n] for n in names if n in stats]


def goals(stats):
    """(goal, measured, met or None) for the goals of issue #18 that these conditions measure."""
    out = []

    def add(text, names, key, limit, unit):
        rows = [(n, stats[n]) for n in names if n in stats]
        if not rows:
            out.append((text, "not measured", None))
            return
        worst = max(rows, key=lambda r: r[1][key] if r[1][key] is not None else float("inf"))
        v = worst[1][key]
        out.append((text, "worst %s: %s %s" % (worst[0], monte_carlo.f(v), unit), v is not None and v <= limit))

    elev = ["elev_up13", "elev_up20", "elev_up30"]
    rooms = [n for n in stats if n.startswith("room_")]
    add("talkers up to 30 deg above the ears: azimuth median <= 3 deg", elev, "az_median", 3.0, "deg")
    add("talkers up to 30 deg above the ears: horizontal range median <= 15 %", elev, "range_pct_median", 15.0, "%")
    add("3-D rooms RT60 0.3-0.9 s: azimuth median <= 3 deg", rooms, "az_median", 3.0, "deg")
    add("3-D rooms RT60 0.3-0.9 s: range median <= 15 %", rooms, "range_pct_median", 15.0, "%")
    fb = [(n, stats[n]["front_back_rate"]) for n in rooms]
    if fb:
        n, v = min(fb, key=lambda r: r[1])
        out.append(("3-D rooms: front/back >= 98 %", "worst %s: %.0f %%" % (n, 100 * v), v >= 0.98))
    add("diffuse babble at 10 dB, in-band interferer 6 dB weaker: azimuth median <= 3 deg",
        ["babble_10db", "interferer_6db"], "az_median", 3.0, "deg")
    add("talker who falls silent after 3 s: final estimate within 3 deg of the one at 3 s (median)",
        ["talker_3s_then_silent"], "drift_median", 3.0, "deg")
    add("speech at -5 dB: azimuth median <= 5 deg", ["speech_m5db"], "az_median", 5.0, "deg")
    add("non-KEMAR heads with the KEMAR model: azimuth median <= 3 deg",
        ["sphere_kemar_model", "kemar_x1.1_kemar_model"], "az_median", 3.0, "deg")
    if "paper" in stats:
        own = [(n, stats[n]["az_median"]) for n in ("sphere_own_sofa", "kemar_x1.1_own_sofa") if n in stats]
        if own:
            n, v = max(own, key=lambda r: r[1])
            limit = stats["paper"]["az_median"] + 1.0
            out.append(("non-KEMAR heads with their own SOFA: azimuth median <= paper's + 1 deg",
                        "worst %s: %.2f deg (limit %.2f)" % (n, v, limit), v <= limit))
    cw = [(n, s["confidently_wrong"]) for n, s in stats.items()]
    bad = [f"{n} {k}/{stats[n]['n']}" for n, k in cw if k]
    out.append(("confidently wrong: 0 runs in every condition", "; ".join(bad) if bad else "0 in every condition",
                not bad))
    return out


def nees_in_band(data):
    """(runs with their mean NEES inside NEES_BAND, converged runs)."""
    nees = [r["nees_mean"] for r in data["runs"] if r["nees_mean"] is not None]
    return sum(NEES_BAND[0] <= x <= NEES_BAND[1] for x in nees), len(nees)


def section(data):
    """Markdown lines of the section."""
    stats = data["stats"]
    lines = [TITLE, "",
             "Scenes rendered independently of binloc by bench/scenes/ (time-varying HRIRs per 11.6 ms block with "
             "Hann cross-fades, delay-aligned bilinear interpolation of the SOFA set at any elevation, propagation "
             "delay and 1/r; the head still for 1 s, turning +-45 deg until 4 s, sliding 1 m along its turned "
             "interaural axis away from the source until 10 s, still until 14 s; one static source 1-3 m away at a "
             "random azimuth; 44.1 kHz). Conditions and their parameters: bench/scenes/conditions.py; rooms: 3-D "
             "pyroomacoustics shoeboxes, the direct path and the 6 first-order images (floor, ceiling, walls) each through the HRIR "
             "of its arrival direction in the moving head frame, the rest of pyroomacoustics' hybrid (image "
             "sources + ray tracing) response as a diffuse binaural tail. SNR: target power at the ears over the "
             "white sensor noise, broadband. binloc_replay with its defaults (KEMAR model) unless the condition "
             "says `own_sofa` (`--hrtf` with the head's own file). The heads: a rigid sphere (analytic) and KEMAR "
             "scaled by 1.1; no package reachable here ships a human HRTF.", "",
             "Scores per run (bench/scenes/score.py), in the head frame at the end of the run: azimuth error, "
             "horizontal range error (|.| for median / p90, the signed median apart), front/back; time to "
             "certainty: from when the entropy stays under %g nats (binloc_eval.py's threshold; censored at the "
             "run's end); confidently wrong: at some time the entropy under that threshold while the estimate is "
             "more than 20 deg off or on the wrong side of the interaural axis (sources more than 10 deg off the "
             "axis); NEES: mean over the last half of a converged run (initialised throughout it, final error < "
             "20 deg), consistent about 2. Medians and 90th percentiles over the seeds." % data["certainty_nats"], "",
             "Command: `%s` (scenes cached in bench/.scenes_cache and reused)%s" % (
                 data["command"], "; binloc_replay: " + data["label"] if data.get("label") else ""), "",
             monte_carlo.table(stats).rstrip("\n"), ""]
    inside, total = nees_in_band(data)
    g = goals(stats) + [("NEES within its 95 %% band [%.3f, %.2f] over the last half of every converged run" % NEES_BAND,
                         "%d of %d converged runs" % (inside, total), total > 0 and inside == total)]
    lines += ["Issue #18's goals on these conditions:", "", "| goal | measured | verdict |", "|---|---|---|"]
    lines += ["| %s | %s | %s |" % (a, b, {True: "met", False: "**missed**", None: "not measured"}[c]) for a, b, c in g]
    lines += [""]
    return lines


def splice(path, lines):
    with open(path) as fh:
        text = fh.read().split("\n")
    start = next((i for i, l in enumerate(text) if l == TITLE), None)
    if start is None:
        start = end = next((i for i, l in enumerate(text) if l.startswith("## Appendix")), len(text))
    else:
        end = next((i for i in range(start + 1, len(text)) if text[i].startswith("## ")), len(text))
    text[start:end] = lines
    with open(path + ".tmp", "w") as fh:
        fh.write("\n".join(text))
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", required=True)
    ap.add_argument("--splice", required=True, help="the RESULTS.md to update")
    a = ap.parse_args()
    with open(a.json) as fh:
        splice(a.splice, section(json.load(fh)))


if __name__ == "__main__":
    main()
