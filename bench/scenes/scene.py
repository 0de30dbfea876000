#!/usr/bin/env python3
"""Renders one scene of a named condition: what binloc_replay reads, and the truth.

  bench/.venv/bin/python bench/scenes/scene.py --condition paper --seed 1 --out /tmp/s1

writes OUT/scene.wav (stereo float32 at 44.1 kHz, channel 0 = left ear), OUT/traj.csv (the head
pose in the world, `t,x,y,yaw`, 50 Hz), OUT/truth.json (condition, parameters, the source in the
world, the trajectory's parameters, the SOFA file binloc_replay should be given with --hrtf, if
any) and prints OUT/truth.json. Then:

  binloc_replay --wav OUT/scene.wav --trajectory OUT/traj.csv --out OUT/est.csv [--hrtf ...]
"""
import argparse
import json
import os
import sys

import numpy as np
import scipy.io.wavfile
import scipy.signal

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import conditions  # noqa: E402
import heads  # noqa: E402
import render  # noqa: E402
import signals  # noqa: E402
from hrir import HrirSet  # noqa: E402
from motion import Trajectory  # noqa: E402
from directions import fibonacci_sphere  # noqa: E402

FS = 44100.0
EAR_HEIGHT = 1.2  # m above the floor, in rooms (anechoic scenes have no floor: ears at z = 0)
TURN = np.radians(45.0)
SLIDE = 1.0  # m
BABBLE_TALKERS = 24
ROOM_MARGIN = 0.5  # m from every wall: the head's whole path and the source
# espeak-ng voices, head SOFA files and (monte_carlo.py) rendered scenes, made once and reused
DEFAULT_CACHE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), ".scenes_cache")
_hrir_sets = {}


def hrir_set(path):
    if path not in _hrir_sets:
        _hrir_sets[path] = HrirSet(path, FS, render.NFFT)
    return _hrir_sets[path]


def geometry(p, seed):
    """Head trajectory, source position (x, y, z) in the world, ear height, room (or None)."""
    rng = np.random.default_rng([seed, 11])
    for _ in range(10000):
        rng_h = rng.uniform(1.0, 3.0)
        az = rng.uniform(-np.pi, np.pi)
        turn = TURN * rng.choice([-1.0, 1.0])
        dims = [rng.uniform(5.0, 8.0), rng.uniform(4.0, 6.0), rng.uniform(2.6, 3.2)] if p["rt60_s"] else None
        start = (rng.uniform(ROOM_MARGIN, dims[0] - ROOM_MARGIN), rng.uniform(ROOM_MARGIN, dims[1] - ROOM_MARGIN),
                 rng.uniform(-np.pi, np.pi)) if dims else (0.0, 0.0, 0.0)
        ear = EAR_HEIGHT if dims else 0.0
        src_xy = np.array(start[:2]) + rng_h * np.array([np.cos(start[2] + az), np.sin(start[2] + az)])
        if dims:
            z = rng.uniform(1.0, 1.9)
        else:
            z = ear + rng_h * np.tan(np.radians(p["elevation_deg"] or 0.0))
        if p["motion"] == "static":
            traj = Trajectory(start)
        else:
            # Slide away from the source: the source's side of the turned interaural axis.
            probe = Trajectory(start, turn)
            side = np.sign(probe.in_head_frame(5.0, src_xy)[1]) or 1.0
            traj = Trajectory(start, turn, (1.0, 4.0), -side * SLIDE, 10.0)
        if dims:
            ends = [traj.pose(0.0), traj.pose(p["duration_s"])]
            inside = all(ROOM_MARGIN <= c[0] <= dims[0] - ROOM_MARGIN and ROOM_MARGIN <= c[1] <= dims[1] - ROOM_MARGIN
                         for c in [(e[0], e[1]) for e in ends] + [tuple(src_xy)])
            if not inside:
                continue
        return traj, np.array([src_xy[0], src_xy[1], z]), ear, dims
    raise RuntimeError("no room geometry found")


def emitted(kind, n, rng, cache):
    if kind == "band":
        return signals.band_noise(n, FS, rng)
    if kind == "speech":
        return signals.speech(n, FS, rng, cache)
    raise ValueError(f"unknown signal '{kind}' (band, speech)")


def power(x, n_on):
    return float(np.mean(x[:n_on] ** 2))


def render_scene(name, seed, out, cache=DEFAULT_CACHE):
    p = conditions.condition(name)
    os.makedirs(out, exist_ok=True)
    duration = p["duration_s"]
    n = int(round(duration * FS))
    head_path = heads.head_sofa(p["head"], os.path.join(cache, "heads"))
    voices = os.path.join(cache, "voices")
    hr = hrir_set(head_path)
    traj, source, ear, dims = geometry(p, seed)
    t_blocks = render.block_times(n, FS)
    truth = {"condition": name, "seed": seed, "params": p, "sample_rate": FS, "duration_s": duration,
             "source_world": source.tolist(), "ear_height": ear, "trajectory": traj.to_dict(),
             "head_sofa": head_path, "replay_hrtf": head_path if p["replay_hrtf"] == "own" else None}

    # The target: its direct path, and in a room its early images and its late tail.
    max_dist = 30.0 if dims else 6.0
    pre = render.pre_roll(max_dist, FS)
    sig = emitted(p["signal"], render.emitted_length(n, pre), np.random.default_rng([seed, 21]), voices)
    if p["talk_until_s"] is not None:
        sig = signals.gate(sig, FS, p["talk_until_s"] + pre / FS)
        truth["talk_until_s"] = p["talk_until_s"]
    if dims:
        from room import Room  # pyroomacoustics (bench/.venv) only for rooms: anechoic scenes need numpy, scipy, h5py
        room = Room(dims, p["rt60_s"], source, [*traj.pose(0.0)[:2], ear], FS)
        target = np.zeros((n, 2))
        for img, g in zip(room.images, room.damping):
            target += render.render_point(hr, sig, pre, render.head_frame(traj, t_blocks, img, ear), g, n)
        tail = room.diffuse_tail(hr, np.random.default_rng([seed, 31]))
        for ear_i in range(2):
            target[:, ear_i] += scipy.signal.oaconvolve(sig[pre:pre + n], tail[:, ear_i])[:n]
        truth["room"] = {"dims_m": dims, "rt60_s": p["rt60_s"], "absorption": room.absorption,
                         "early_images": len(room.images), "drr_db_at_start": room.drr_db}
    else:
        target = render.render_point(hr, sig, pre, render.head_frame(traj, t_blocks, source, ear), 1.0, n)
    n_on = n if p["talk_until_s"] is None else int(p["talk_until_s"] * FS)
    p_target = power(target, n_on)
    mix = target.copy()

    if p["interferer_db"] is not None:
        rng = np.random.default_rng([seed, 41])
        h = rng.uniform(1.0, 3.0)
        az0 = np.arctan2(source[1] - traj.y0, source[0] - traj.x0)  # the target's bearing in the world
        az = az0 + rng.choice([-1.0, 1.0]) * rng.uniform(np.radians(60), np.pi)
        ipos = np.array([traj.x0 + h * np.cos(az), traj.y0 + h * np.sin(az), ear])
        isig = signals.band_noise(render.emitted_length(n, pre), FS, rng)
        inter = render.render_point(hr, isig, pre, render.head_frame(traj, t_blocks, ipos, ear), 1.0, n)
        mix += inter * np.sqrt(p_target * 10 ** (p["interferer_db"] / 10) / power(inter, n))
        truth["interferer_world"] = ipos.tolist()
    if p["babble_snr_db"] is not None:
        rng = np.random.default_rng([seed, 51])
        az, el = fibonacci_sphere(BABBLE_TALKERS)
        irs = hr.impulse_responses(az, el, np.zeros(BABBLE_TALKERS))
        babble = np.zeros((n, 2))
        for k in range(BABBLE_TALKERS):
            voice = signals.babble_voice(k, n, FS, rng, voices)
            for e in range(2):
                babble[:, e] += scipy.signal.oaconvolve(voice, irs[k, e])[:n]
        mix += babble * np.sqrt(p_target / 10 ** (p["babble_snr_db"] / 10) / power(babble, n))
    noise_std = np.sqrt(p_target / 10 ** (p["snr_db"] / 10))
    mix += noise_std * np.random.default_rng([seed, 61]).standard_normal((n, 2))

    scale = 0.5 / np.max(np.abs(mix))
    scipy.io.wavfile.write(os.path.join(out, "scene.wav"), int(FS), (mix * scale).astype(np.float32))
    traj.write_csv(os.path.join(out, "traj.csv"), duration)
    truth["noise_std"] = float(noise_std * scale)
    with open(os.path.join(out, "truth.json"), "w") as f:
        json.dump(truth, f, indent=1)
    return truth


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--condition", required=True, choices=list(conditions.CONDITIONS))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", required=True)
    ap.add_argument("--cache", default=DEFAULT_CACHE, help="espeak-ng voices and head SOFA files, made once")
    a = ap.parse_args()
    render_scene(a.condition, a.seed, a.out, a.cache)
    print(os.path.join(a.out, "truth.json"))


if __name__ == "__main__":
    main()
