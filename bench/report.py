#!/usr/bin/env python3
"""Writes bench/RESULTS.md and the plots from the outputs of bench/run_bench.sh (bench/work/)."""
import argparse
import datetime
import glob
import json
import math
import os
import re
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenes"))
import results_section  # noqa: E402  (section 5, also spliced into an existing RESULTS.md on its own)

PEER_ORDER = ["stage1", "gcc_phat", "SRP_matched", "MUSIC_matched", "NormMUSIC_matched", "MUSIC_2a", "NormMUSIC_2a"]
LABEL = {"stage1": "**our stage 1**", "gcc_phat": "GCC-PHAT + Woodworth", "SRP_matched": "pra SRP-PHAT (d matched)",
         "MUSIC_matched": "pra MUSIC (d matched)", "NormMUSIC_matched": "pra NormMUSIC (d matched)",
         "MUSIC_2a": "pra MUSIC (d = 2a)", "NormMUSIC_2a": "pra NormMUSIC (d = 2a)"}
CHANCE_Z = 3.0  # front/back "better than chance": one-sided binomial z-score above 3 (p < 0.0014)


def sh(*cmd, cwd=None):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, cwd=cwd).stdout.strip()
    except OSError:
        return ""


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def gbench(work):
    """{program: {"cmd": ..., "rows": {benchmark name: row}}} from Google Benchmark JSON files."""
    out = {}
    for path in sorted(glob.glob(os.path.join(work, "gbench", "*.json"))):
        name = os.path.basename(path)[:-5]
        data = load_json(path)
        if not data:
            continue
        with open(os.path.join(work, "text", name + ".cmd")) as f:
            cmd = f.read().strip()
        out[name] = {"cmd": cmd, "rows": {b["name"]: b for b in data.get("benchmarks", [])},
                     "context": data.get("context", {})}
    return out


def us(row, key="cpu_time"):
    scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[row.get("time_unit", "ns")]
    return row[key] * scale


def fmt(v, digits=2):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "n/a"
    return f"{v:.{digits}f}"


def counters(row):
    skip = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads", "iterations", "real_time",
            "cpu_time", "time_unit", "family_index", "per_family_instance_index", "aggregate_name", "aggregate_unit",
            "error_occurred", "error_message", "label"}
    return {k: v for k, v in row.items() if k not in skip}


def front_back_z(success, n):
    return (success * n - n / 2) / math.sqrt(n / 4) if n else 0.0


class Report:
    def __init__(self, args):
        self.args, self.work, self.root = args, args.work, args.root
        self.lines, self.summary, self.notes = [], [], []
        self.peers = load_json(os.path.join(self.work, "peers.json"))
        self.system = load_json(os.path.join(self.work, "system.json")) or {}
        self.gb = gbench(self.work)

    def w(self, *lines):
        self.lines.extend(lines)

    def goal(self, text, measured, met, command):
        self.summary.append((text, measured, {True: "met", False: "**missed**", None: "not measured"}[met], command))

    # ---- 1. short-term localisation ------------------------------------------------------------
    def localisation(self):
        self.w("## 1. Short-term localisation against the peers", "")
        if not self.peers:
            self.w("Not measured: bench/peers.py produced no results (see the make bench output).", "")
            self.goal("stage 1 median error below every peer", "n/a", None, "")
            return
        p = self.peers
        self.w("Frames: rendered once by the library's renderer (`binloc_render_frames`, KEMAR SOFA, 1-degree HRTF grid, "
               "source at 1 m), 36 azimuths 2.5 + 10k deg (off the 1-degree grid and off the measured 5-degree ring), "
               "12 windows of 50 ms per azimuth, SNR per the renderer's definition (noise fixed by the source power "
               "straight ahead). Sources: the paper's band noise (1 kHz centre, 1 kHz wide) and espeak-ng speech "
               "(`bench/speech.txt`); speech windows count only when their noise-free power is at least 10% of the mean. "
               "Every method analyses 500-1500 Hz (stage 1's band). Peers: GCC-PHAT (band-limited PHAT, 8x "
               f"interpolation) with Woodworth's law, a = {p['head_radius_m'] * 1e3:.1f} mm, band factor {p['band_factor']} "
               "(stage 3's fit to KEMAR); pyroomacoustics 0.10.1 SRP-PHAT / MUSIC / NormMUSIC on two free-field "
               f"microphones on the interaural axis, 1-degree grid, STFT {p['nfft_doa']} points, spacing either "
               f"2a = {p['spacings_m']['2a'] * 1e3:.0f} mm or 'matched' = {p['spacings_m']['matched'] * 1e3:.0f} mm "
               "(free-field delay d/c equal to the fitted model's largest ITD, the best a free-field array can do on "
               "this head). The peers' 1-degree grid is at integer degrees, so their error has a 0.5-degree floor.", "")
        self.w("Errors in degrees. *lateral* = front/back folded (every method); *full* = the azimuth error itself "
               "(only a method that tells front from back can have it small). Front/back success over the windows "
               "more than 10 deg off the interaural axis; chance is 50%. Time per window: see the timing table.", "")
        cmd = ("`bench/.venv/bin/python bench/peers.py --frames bench/work/frames --azimuth-cli binloc_azimuth "
               "--out bench/work/peers.json` (frames from `binloc_render_frames --source band|bench/work/speech.wav "
               "--snr S --windows 12 --seed 1 --out bench/work/frames/frames_<source>_snr<S>`)")
        self.w("Command: " + cmd, "")
        worst_margin, lateral_margin, fb_ok, fb_peer_max = [], [], True, 0.0
        for source in ("band", "speech"):
            conds = sorted([c for c in p["conditions"] if c["source"] == source], key=lambda c: c["snr_db"])
            if not conds:
                continue
            snrs = [c["snr_db"] for c in conds]
            self.w(f"### {'Band noise' if source == 'band' else 'Speech (espeak-ng)'}", "",
                   "windows scored: " + ", ".join(f"{c['snr_db']} dB: {c['windows_on']}/{c['windows_total']}" for c in conds), "")
            head = "| method | " + " | ".join(f"lateral {s} dB med / p90" for s in snrs) + " | " + \
                   " | ".join(f"full {s} dB med / p90" for s in snrs) + " | " + " | ".join(f"front/back {s} dB" for s in snrs) + " |"
            self.w(head, "|" + "---|" * (1 + 3 * len(snrs)))
            for m in PEER_ORDER:
                if m not in conds[0]["methods"]:
                    continue
                r = [c["methods"][m] for c in conds]
                self.w(f"| {LABEL[m]} | " + " | ".join(f"{fmt(x['lateral_median_deg'])} / {fmt(x['lateral_p90_deg'])}" for x in r)
                       + " | " + " | ".join(f"{fmt(x['full_median_deg'])} / {fmt(x['full_p90_deg'])}" for x in r)
                       + " | " + " | ".join(f"{100 * x['front_back_success']:.0f}%" for x in r) + " |")
            self.w("")
            for c in conds:
                ours = c["methods"]["stage1"]
                best_peer = min((v["lateral_median_deg"], k) for k, v in c["methods"].items() if k != "stage1")
                worst_margin.append((best_peer[0] - ours["full_median_deg"], source, c["snr_db"], ours["full_median_deg"], best_peer))
                lateral_margin.append((best_peer[0] - ours["lateral_median_deg"], source, c["snr_db"],
                                       ours["lateral_median_deg"], best_peer))
                n = ours.get("front_back_windows", 0)
                if front_back_z(ours["front_back_success"], n) <= CHANCE_Z:
                    fb_ok = False
                for k, v in c["methods"].items():
                    if k != "stage1" and front_back_z(v["front_back_success"], v.get("front_back_windows", 0)) > CHANCE_Z:
                        fb_ok = False
                    if k != "stage1":
                        fb_peer_max = max(fb_peer_max, v["front_back_success"])
        for kind, margins in (("like for like: lateral (folded) errors of all", lateral_margin),
                              ("strict: our full (unfolded) error vs the peers' folded one", worst_margin)):
            m = min(margins)
            self.goal(f"stage 1 median error lower than every peer at every SNR ({kind})",
                      f"closest case {m[1]} {m[2]} dB: ours {fmt(m[3])} deg vs {LABEL[m[4][1]]} {fmt(m[4][0])} deg",
                      m[0] > 0, "bench/peers.py")
            if m[0] <= 0:
                c = next(c for c in p["conditions"] if c["source"] == m[1] and c["snr_db"] == m[2])["methods"]["stage1"]
                self.notes.append(
                    f"Median error, {kind}: missed at {m[1]} {m[2]} dB by {fmt(-m[0])} deg ({fmt(m[3])} vs "
                    f"{fmt(m[4][0])}). There our front/back success is {100 * c['front_back_success']:.0f}%: the "
                    f"{100 * (1 - c['front_back_success']):.0f}% of windows with the mirror chosen carry errors of up to "
                    f"180 deg and pull the median of the unfolded error up; our lateral (folded) median there is "
                    f"{fmt(c['lateral_median_deg'])} deg. The peers are scored folded, i.e. they are never charged "
                    "for front/back.")
        ours_fb = [c["methods"]["stage1"]["front_back_success"] for c in p["conditions"]]
        self.goal("only stage 1 resolves front/back from one window better than chance",
                  f"ours {100 * min(ours_fb):.0f}-{100 * max(ours_fb):.0f}%, peers at most {100 * fb_peer_max:.0f}% "
                  f"(chance 50%; test z > {CHANCE_Z:.0f})", fb_ok, "bench/peers.py")
        self.localisation_timing()
        self.crb()

    def localisation_timing(self):
        p = self.peers
        self.w("### Time per window", "")
        rows = []
        lik = self.gb.get("likelihood_bench", {}).get("rows", {}).get("BM_ProcessWindow")
        if lik:
            rows.append(("**our stage 1**, `AzimuthEstimator::process` (C++, Google Benchmark)",
                         f"{us(lik) / 1e3:.3f} CPU, {us(lik, 'real_time') / 1e3:.3f} wall",
                         f"`scripts/in_netns.sh {self.gb['likelihood_bench']['cmd']} --benchmark_filter=BM_ProcessWindow`"))
        rows.append(("our stage 1 through the `binloc_azimuth` CLI (marginal wall time per window, file I/O included; "
                     "a difference of two whole runs, noisy on a loaded machine)",
                     f"{p['stage1_cli_ms_per_window']:.3f} wall", "bench/peers.py (wall(all windows) - wall(1 window))"))
        band10 = next((c for c in p["conditions"] if c["source"] == "band" and c["snr_db"] == 10), p["conditions"][0])
        for m in PEER_ORDER[1:]:
            if m in band10["methods"]:
                rows.append((LABEL[m] + " (Python, numpy)", f"{band10['methods'][m]['ms_per_window']:.3f} wall",
                             "bench/peers.py (band noise, 10 dB)"))
        self.w("| method | ms per 50 ms window | command |", "|---|---|---|")
        self.w(*[f"| {a} | {b} | {c} |" for a, b, c in rows])
        self.w("", "The peers run in Python (pyroomacoustics' own implementation); their times are not a like-for-like "
               "comparison of algorithms with our C++, only what a user of each gets.", "")
        if lik:
            t = us(lik) / 1e3
            self.goal("stage 1 at most 0.2 ms per window", f"{t:.3f} ms CPU ({us(lik, 'real_time') / 1e3:.3f} ms wall)",
                      t <= 0.2, f"{self.gb['likelihood_bench']['cmd']} --benchmark_filter=BM_ProcessWindow")
        else:
            self.goal("stage 1 at most 0.2 ms per window", "likelihood_bench missing", None, "")

    def crb(self):
        lb = self.gb.get("likelihood_bench")
        self.w("### Spread against the time-delay Cramer-Rao bound", "")
        if not lb:
            self.w("likelihood_bench missing.", "")
            self.goal("spread at most 1.5 x CRB at 10 dB and above", "n/a", None, "")
            return
        rows = []
        for name, row in lb["rows"].items():
            args = dict(re.findall(r"(snr_db|az_deg):(-?\d+)", name))
            if name.startswith("BM_AzimuthSpread") and len(args) == 2:
                rows.append((args["snr_db"], args["az_deg"], {"row": row}))
        self.w("From the stage-1 engineer's likelihood_bench (band noise at 1 m, 400 windows per cell; CRB of the "
               "interaural delay, Knapp & Carter, converted to azimuth by the HRTF's ITD slope; RMS error of the best "
               "azimuth with front/back resolved to the nearer of truth and mirror).", "",
               f"Command: `scripts/in_netns.sh {lb['cmd']} --benchmark_filter=BM_AzimuthSpread`", "",
               "| SNR dB | azimuth deg | RMS deg | CRB deg | ratio |", "|---|---|---|---|---|")
        worst = 0.0
        for snr, az, r in sorted(rows, key=lambda x: (int(x[0]), int(x[1]))):
            row = r["row"]
            self.w(f"| {snr} | {az} | {fmt(row.get('rms_deg'), 3)} | {fmt(row.get('crb_deg'), 3)} | {fmt(row.get('ratio'))} |")
            if int(snr) >= 10:
                worst = max(worst, row.get("ratio", 0.0))
        self.w("")
        # Where does the excess come from? With a fixed error floor b (grid, interpolation, model)
        # and a noise part k x CRB^2: rms^2 = b^2 + k crb^2, solved from the 10 and 20 dB cells.
        cells = {(int(a), int(b)): r["row"] for a, b, r in rows}
        fits = []
        for az in sorted({a for _, a in cells}):
            c10, c20 = cells.get((10, az)), cells.get((20, az))
            if c10 and c20 and c10["crb_deg"] > c20["crb_deg"]:
                k = (c10["rms_deg"] ** 2 - c20["rms_deg"] ** 2) / (c10["crb_deg"] ** 2 - c20["crb_deg"] ** 2)
                floor2 = c20["rms_deg"] ** 2 - k * c20["crb_deg"] ** 2
                fits.append((az, math.sqrt(max(floor2, 0.0)), math.sqrt(max(k, 0.0))))
        if fits:
            self.w("Decomposition rms^2 = b^2 + k crb^2 from the 10 and 20 dB cells (b: an SNR-independent error floor "
                   "such as grid refinement or HRTF interpolation; sqrt(k): the noise part as a multiple of the bound):", "",
                   "| azimuth deg | floor b deg | sqrt(k) |", "|---|---|---|",
                   *[f"| {az} | {b:.3f} | {k:.2f} |" for az, b, k in fits], "")
        met = worst <= 1.5
        self.goal("spread at most 1.5 x the time-delay CRB at 10 dB and above", f"worst ratio {worst:.2f}", met,
                  f"{lb['cmd']} --benchmark_filter=BM_AzimuthSpread")
        if not met and fits:
            az, b, k = max(fits, key=lambda f: f[1])
            r10, r20 = cells[(10, az)]["ratio"], cells[(20, az)]["ratio"]
            self.notes.append(f"CRB ratio: worst {worst:.2f} against 1.5 (by {100 * (worst / 1.5 - 1):.0f}%). At {az} deg the "
                              f"ratio is {r10:.2f} at 10 dB and {r20:.2f} at 20 dB; the two cells fit an SNR-independent "
                              f"error floor b = {b:.3f} deg plus a noise part of {k:.2f} x the CRB "
                              f"({'within' if k <= 1.5 else 'above'} the 1.5 goal). A floor does not shrink with SNR while "
                              "the bound does, so it dominates at high SNR; its likely sources are the refinement between "
                              "grid points and the HRTF interpolation (section 1, *Spread against the CRB*).")

    # ---- 2. filter and controller -------------------------------------------------------------
    def filter_control(self):
        self.w("## 2. Filter and controller cost", "")
        for prog, title, pattern in (("filter_bench", "GmSrUkf step vs hypothesis count", r"BM_FilterStep"),
                                     ("control_bench", "Control step per strategy vs hypothesis count", r"BM_ControlStep")):
            self.w(f"### {title}", "")
            g = self.gb.get(prog)
            if not g:
                self.w(f"{prog} is not built at this commit.", "")
                continue
            self.w(f"Command: `scripts/in_netns.sh {g['cmd']} --benchmark_filter={pattern}`", "",
                   "| benchmark | CPU us | wall us | counters |", "|---|---|---|---|")
            key = []
            for name, row in g["rows"].items():
                if re.match(pattern, name):
                    c = ", ".join(f"{k} {fmt(v, 0) if isinstance(v, float) else v}" for k, v in counters(row).items())
                    self.w(f"| {name} | {fmt(us(row), 1)} | {fmt(us(row, 'real_time'), 1)} | {c} |")
                    key.append(f"{name.replace('BM_', '')}: {fmt(us(row), 1)} us")
            self.w("")
            self.summary.append((title + " (CPU time; no goal in this issue)", "; ".join(key), "-", g["cmd"]))

    # ---- 3. whole system ----------------------------------------------------------------------
    def whole_system(self):
        self.w("## 3. Whole system", "")
        rp = self.system.get("replay", {})
        self.w("### Replay real-time factor", "")
        if "realtime_factor" in rp:
            self.w(f"60 s of rendered audio (band noise, 1.5 m, 40 deg, 20 dB, static head): wall {rp['wall_s']:.3f} s "
                   f"(best of 3: {', '.join(f'{x:.3f}' for x in rp['walls_s'])}), **{rp['realtime_factor']:.0f}x real time**, "
                   f"{rp['filter_steps']} filter steps; process start, HRTF load and the detector's calibration included.", "",
                   f"Command: `{rp['command']}` (inputs made by bench/system.py)", "")
            if "fixed_wall_s" in rp:
                self.w(f"The same on 1 s of audio takes {rp['fixed_wall_s']:.3f} s (process start, HRTF load, detector "
                       f"calibration): the marginal speed over the other 59 s is {rp['marginal_realtime_factor']:.0f}x real time.", "")
            met = rp["realtime_factor"] >= 100
            self.goal("replay at least 100x faster than real time", f"{rp['realtime_factor']:.0f}x on 60 s" +
                      (f" ({rp['marginal_realtime_factor']:.0f}x marginal)" if "fixed_wall_s" in rp else ""),
                      met, "bench/system.py (binloc_replay on 60 s)")
            if not met and "fixed_wall_s" in rp:
                self.notes.append(f"Replay: {rp['realtime_factor']:.0f}x against 100x (missed by a factor "
                                  f"{100 / rp['realtime_factor']:.1f}). Of the {rp['wall_s']:.2f} s, {rp['fixed_wall_s']:.2f} s "
                                  "is the fixed cost of one run (measured on 1 s of audio); the per-second cost after it gives "
                                  f"{rp['marginal_realtime_factor']:.0f}x. A 60 s file is too short to amortise the start-up.")
        else:
            self.w(f"Not measured: {rp.get('missing', 'no result')}.", "")
            self.goal("replay at least 100x faster than real time", rp.get("missing", "n/a"), None, "")
        self.w("### Closed-loop simulator speed", "")
        sim = self.system.get("sim", {})
        if sim.get("runs"):
            self.w("| scenario | strategy | simulated s | wall s | x real time | time to 5 deg s | final az err deg | front/back | command |",
                   "|---|---|---|---|---|---|---|---|---|")
            for r in sim["runs"]:
                s = r.get("summary", {})
                self.w(f"| {r['scenario']} | {r['strategy']} | {fmt(s.get('duration_s'), 1)} | {fmt(s.get('wall_time_s'), 3)} | "
                       f"{fmt(s.get('realtime_factor'), 0)} | {fmt(s.get('time_to_5deg_s'), 2)} | {fmt(s.get('final_azimuth_error_deg'))} | "
                       f"{s.get('front_back_correct', r.get('error', 'n/a'))} | `{r['command']}` |")
            self.w("")
            speeds = [r["summary"]["realtime_factor"] for r in sim["runs"] if "realtime_factor" in r.get("summary", {})]
            if speeds:
                self.summary.append(("closed-loop simulator speed (no goal)", f"{min(speeds):.0f}x to {max(speeds):.0f}x real time "
                                     f"over {len(speeds)} runs", "-", "binloc_sim (see section 3)"))
        else:
            self.w(f"Not measured: {sim.get('missing', 'no result')}.", "")
        self.component()

    def component(self):
        comp = self.system.get("component", {})
        self.w("### Component latency and jitter in the running graph; nodelet manager memory", "")
        p99s = []
        for key, r in comp.items():
            self.w(f"**{key}**: `{r.get('command', '')}`", "")
            if "output" in r:
                lines = [l for l in r["output"].splitlines() if re.search(r"p50|p99|miss|window:|component_latency", l)]
                if lines:
                    self.w("```", *lines[-14:], "```", "")
                for l in lines:
                    m = re.match(r"audio-to-posterior latency \(ms\): p50 \S+\s+p99 (\S+)", l.strip())
                    if m:
                        p99s.append((float(m.group(1)), key))
            if r.get("managers_seen"):
                self.w(f"nodelet manager peak resident memory (VmHWM): **{r['manager_vmhwm_mib']:.1f} MiB**; locked mappings "
                       f"(VmLck, mlockall of the real-time tasks; counts mapped size, more than is resident) {r.get('manager_vmlck_mib', 0):.1f} MiB, "
                       f"{r.get('manager_threads', 0)} threads (exit code {r['exit_code']}, {r['run_s']:.0f} s)", "")
            elif "missing" in r:
                self.w(f"Not measured: {r['missing']}", "")
        if p99s:
            worst = max(p99s)
            self.goal("latency p99 at most 5 ms", "; ".join(f"{k}: {v:.3f} ms" for v, k in p99s), worst[0] <= 5.0,
                      "catkin_ws/src/binloc_core/bench/component_latency.sh 30 none|other")
            for v, k in p99s:
                if v > 5.0:
                    self.notes.append(f"Latency p99 ({k}): {v:.3f} ms against 5 ms (by {v - 5.0:.1f} ms). That run puts "
                                      "stress-ng on the other core of this 2-core machine, which is also shared with the other "
                                      "engineers' jobs (load average in the header). Compare the two runs in section 3: where the p50 "
                                      "and the filter compute time are the same as in the idle run, the tail is time spent "
                                      "waiting for the CPU between the chunk's arrival and the release, not computation.")
        else:
            self.goal("latency p99 at most 5 ms", "component latency benchmark not available", None, "")
        mem = [(r["manager_vmhwm_mib"], k) for k, r in comp.items() if r.get("managers_seen")]
        if mem:
            self.summary.append(("nodelet manager peak resident memory (no goal)",
                                 "; ".join(f"{k}: {v:.1f} MiB" for v, k in mem), "-", "bench/system.py"))

    # ---- 4. scaling ---------------------------------------------------------------------------
    def scaling(self):
        self.w("## 4. Scaling of stage 1", "")
        g = self.gb.get("stage1_scaling")
        if not g:
            self.w("stage1_scaling did not run.", "")
            return
        self.w(f"Command: `scripts/in_netns.sh {g['cmd']}` (source catkin_ws/src/binloc_core/bench/peers/stage1_scaling.cpp)", "",
               "![stage-1 cost scaling](scaling.png)", "",
               "| benchmark | directions | band bins | STFT frames | CPU us | wall us |", "|---|---|---|---|---|---|")
        groups = {"BM_Grid": [], "BM_Band": [], "BM_Window": []}
        for name, row in g["rows"].items():
            fam = name.split("/")[0]
            if fam in groups:
                groups[fam].append(row)
                self.w(f"| {name} | {row.get('directions', 0):.0f} | {row.get('bins', 0):.0f} | {row.get('frames', 0):.0f} | "
                       f"{fmt(us(row), 1)} | {fmt(us(row, 'real_time'), 1)} |")
        self.w("")
        fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
        for ax, (fam, key, xlabel) in zip(axes, (("BM_Grid", "directions", "azimuth grid points (5, 1, 0.5 deg)"),
                                                  ("BM_Band", "bins", "STFT bins in the band (upper edge 1-6 kHz)"),
                                                  ("BM_Window", None, "window length, ms"))):
            rows = groups[fam]
            x = [r[key] if key else float(r["name"].split(":")[-1]) for r in rows]
            ax.plot(x, [us(r) for r in rows], "o-", label="CPU time")
            ax.plot(x, [us(r, "real_time") for r in rows], "s--", alpha=0.6, label="wall time")
            ax.axhline(200.0, color="r", lw=0.8, ls=":", label="goal 0.2 ms (default config)")
            ax.set_xlabel(xlabel)
            ax.set_ylabel("us per window")
            ax.set_ylim(bottom=0)
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.suptitle("Stage 1: cost of one analysis window")
        fig.tight_layout()
        fig.savefig(os.path.join(os.path.dirname(self.args.out), "scaling.png"), dpi=110)
        plt.close(fig)

    def peers_plot(self):
        if not self.peers:
            return
        fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
        for ax, source in zip(axes, ("band", "speech")):
            conds = sorted([c for c in self.peers["conditions"] if c["source"] == source], key=lambda c: c["snr_db"])
            for m in PEER_ORDER:
                if conds and m in conds[0]["methods"]:
                    ax.semilogy([c["snr_db"] for c in conds], [max(c["methods"][m]["lateral_median_deg"], 1e-2) for c in conds],
                                "o-" if m == "stage1" else ".--", lw=2.5 if m == "stage1" else 1,
                                label=LABEL[m].replace("*", ""))
            if conds:
                ax.semilogy([c["snr_db"] for c in conds], [c["methods"]["stage1"]["full_median_deg"] for c in conds], "k^:",
                            label="our stage 1, full (unfolded) error")
            ax.set_title("band noise" if source == "band" else "speech (espeak-ng)")
            ax.set_xlabel("SNR, dB")
            ax.grid(alpha=0.3, which="both")
        axes[0].set_ylabel("median lateral error, deg")
        axes[1].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(os.path.dirname(self.args.out), "peers.png"), dpi=110)
        plt.close(fig)
        self.w("![median lateral error vs SNR](peers.png)", "")

    # ---- 5. broad conditions (issue #18) ---------------------------------------------------------
    def broad_conditions(self):
        data = load_json(os.path.join(self.work, "scenes.json"))
        if not data:
            self.w(results_section.TITLE, "", "Not measured: bench/scenes/monte_carlo.py produced no results "
                   "(see the make bench output).", "")
            return
        self.w(*results_section.section(data))

    # ---- 6. the paper's condition: Monte Carlo of the strategies ------------------------------
    def paper_monte_carlo(self):
        self.w("## 6. The paper's condition: Monte Carlo of the strategies", "",
               "KEMAR, band noise 1 kHz +- 500 Hz at 20 dB, one static source at a random azimuth 1-3 m away, "
               "20 s, the closed-loop simulator per seed and strategy. Time to certainty: the entropy stays "
               "under -4 nats from then on. Command: `catkin_ws/src/binloc_core/scripts/binloc_eval.py "
               "--scenario catkin_ws/src/binloc_core/scenarios/paper.yaml --seeds 50 --jobs 2 "
               "--figures docs/figures`", "")
        path = os.path.join(self.work, "paper_mc.md")
        if not os.path.exists(path) or not open(path).read().strip():
            self.w("Not measured: binloc_eval.py produced no table (see the make bench output).", "")
            return
        self.w(*open(path).read().strip().splitlines(), "",
               "![mean entropy against time per strategy](../docs/figures/paper_entropy.png)", "")

    # ---- appendix -----------------------------------------------------------------------------
    def appendix(self):
        self.w("## Appendix: every benchmark program's figures", "")
        for name, g in self.gb.items():
            self.w(f"### {name}", "", f"Command: `scripts/in_netns.sh {g['cmd']}`", "",
                   "| benchmark | CPU us | wall us | iterations | counters |", "|---|---|---|---|---|")
            for bname, row in g["rows"].items():
                c = ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in counters(row).items())
                self.w(f"| {bname} | {fmt(us(row), 2)} | {fmt(us(row, 'real_time'), 2)} | {row.get('iterations', '')} | {c} |")
            self.w("")
        for path in sorted(glob.glob(os.path.join(self.work, "text", "*.txt"))):
            name = os.path.basename(path)[:-4]
            if name in self.gb:
                continue
            with open(path) as f:
                text = f.read().strip().splitlines()
            with open(os.path.join(self.work, "text", name + ".cmd")) as f:
                cmd = f.read().strip()
            self.w(f"### {name} (whole-run)", "", f"Command: `scripts/in_netns.sh {cmd}`", "", "```", *text[-40:], "```", "")

    def header(self):
        root = self.root
        # BINLOC_BENCH_COMMIT: the commit a tree exported with `git archive` was made from.
        commit = os.environ.get("BINLOC_BENCH_COMMIT") or sh("git", "rev-parse", "--short", "HEAD", cwd=root)
        dirty = "BINLOC_BENCH_COMMIT" not in os.environ and \
            subprocess.run(["git", "diff", "--quiet", "HEAD"], cwd=root, capture_output=True).returncode != 0
        cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
        mem = next((int(l.split()[1]) for l in open("/proc/meminfo") if l.startswith("MemTotal")), 0) / 2 ** 20
        load = [open(os.path.join(self.work, f)).read().strip() for f in ("load_before.txt", "load_after.txt")
                if os.path.exists(os.path.join(self.work, f))]
        return ["# binloc benchmark results", "",
                f"- date: {datetime.datetime.utcnow().strftime('%Y-%m-%dT%H:%M:%SZ')}",
                f"- commit: {commit}{' (working tree has uncommitted changes: figures are of the tree as built)' if dirty else ''}",
                f"- machine: {os.cpu_count()} cores, {cpu}, {mem:.1f} GiB RAM, kernel {os.uname().release}",
                "- load: " + " / ".join(f"{w}: {l}" for w, l in zip(("before", "after"), load)) +
                f"; measurements under `nice -n {self.args.niceness}`. The machine is shared: wall times include "
                "waiting for a core, CPU times do not; the goals on time are judged on CPU time.",
                "- reproduce everything: `make bench` (about 10 minutes, plus about 30 CPU-minutes the first time, when "
                "section 5's scenes are rendered into bench/.scenes_cache; `bench/run_bench.sh` after a build). "
                "Every figure below names its own command; run them from the repository root after "
                "`. scripts/env.sh`, which sets `$BINLOC_DEVEL` and `$BINLOC_BUILD` (default catkin_ws/devel and "
                "catkin_ws/build); `$BINLOC_BUILD/bench_peers` holds the comparison tools that bench/run_bench.sh builds.", ""]

    def write(self):
        self.localisation()
        self.peers_plot()
        self.filter_control()
        self.whole_system()
        self.scaling()
        self.broad_conditions()
        self.paper_monte_carlo()
        self.appendix()
        top = self.header() + ["## Summary: the issue's goals", "", "| goal | measured | verdict | from |", "|---|---|---|---|"]
        top += [f"| {a} | {b} | {c} | `{d}` |" if d else f"| {a} | {b} | {c} | |" for a, b, c, d in self.summary]
        top += [""]
        if self.notes:
            top += ["### Notes on the goals missed", ""] + [f"- {n}" for n in self.notes] + [""]
        text = "\n".join(top + self.lines) + "\n"
        # Commands as a user types them: the devel and build folders by their env.sh variables.
        for var in ("BINLOC_DEVEL", "BINLOC_BUILD"):
            if os.environ.get(var):
                text = text.replace(os.environ[var].rstrip("/"), "$" + var)
        text = text.replace(self.root.rstrip("/") + "/", "")
        with open(self.args.out + ".tmp", "w") as f:
            f.write(text)
        os.replace(self.args.out + ".tmp", self.args.out)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--work", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--niceness", default="0")
    ap.add_argument("--out", required=True)
    Report(ap.parse_args()).write()


if __name__ == "__main__":
    main()
