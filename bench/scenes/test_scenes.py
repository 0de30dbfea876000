"""Tests of the broad-condition scene renderer (bench/scenes) and one end-to-end regression of
binloc on it: the paper condition, 3 seeds, through the workspace's binloc_replay. Runs with
Debian's python3 (numpy, scipy, h5py): anechoic scenes do not need pyroomacoustics."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import render  # noqa: E402
import scene  # noqa: E402
import score  # noqa: E402
from hrir import read_sofa  # noqa: E402
from heads import KEMAR  # noqa: E402


def replay_binary():
    found = shutil.which("binloc_replay")
    if found:
        return found
    devel = os.environ.get("BINLOC_DEVEL", os.path.join(HERE, "..", "..", "catkin_ws", "devel"))
    return os.path.join(devel, "bin", "binloc_replay")


class RendererTest(unittest.TestCase):
    def test_static_source_at_a_measured_direction_is_the_measured_hrir_delayed(self):
        # A still head and a source at a direction KEMAR measured, at a distance of exactly 300
        # samples of propagation: the ear signals are the source through that HRIR, 300 samples
        # late, times 1 m / r, to single-precision rounding.
        ir, pos, fs = read_sofa(KEMAR)
        hr = scene.hrir_set(KEMAR)
        rng = np.random.default_rng(5)
        n = 20 * render.HOP
        pre = render.pre_roll(3.0, fs)
        s = rng.standard_normal(render.emitted_length(n, pre))
        r = 300 * render.C_SOUND / fs
        for i in (np.nonzero((pos[:, 0] == 30) & (pos[:, 1] == 0))[0][0],
                  np.nonzero(pos[:, 1] == 20)[0][3]):
            az, el = np.radians(pos[i, 0]), np.radians(pos[i, 1])
            rel = np.tile([r * np.cos(el) * np.cos(az), r * np.cos(el) * np.sin(az), r * np.sin(el)],
                          (n // render.HOP + 2, 1))
            out = render.render_point(hr, s, pre, rel, 1.0, n)
            for ear in range(2):
                want = np.convolve(s, ir[i, ear])[pre - 300:pre - 300 + n] / r
                self.assertLess(np.max(np.abs(out[:, ear] - want)), 1e-5 * np.max(np.abs(want)),
                                "direction %s, ear %d" % (pos[i, :2], ear))

    def test_the_scene_files_are_what_binloc_replay_reads(self):
        with tempfile.TemporaryDirectory() as tmp:
            truth = scene.render_scene("paper", 2, tmp, os.path.join(tmp, "cache"))
            with open(os.path.join(tmp, "traj.csv")) as f:
                self.assertEqual(f.readline().strip(), "t,x,y,yaw")
            import scipy.io.wavfile
            rate, x = scipy.io.wavfile.read(os.path.join(tmp, "scene.wav"))
            self.assertEqual((rate, x.shape[1], x.dtype), (44100, 2, np.float32))
            self.assertEqual(len(x), int(truth["duration_s"] * rate))


class PaperConditionRegressionTest(unittest.TestCase):
    # Seeds whose source stays on its side of the interaural axis during the turn (1: 0 -> 45 deg,
    # 3: -148 -> 167 deg, 4: -46 -> -1 deg). A source that crosses the axis from behind (seeds 2
    # and 6: -103 -> -58 and -109 -> -64 deg) is localised on its mirror today, confidently
    # (issue #18); add those seeds here when that is fixed.
    def test_binloc_localises_the_paper_condition_within_2_deg_on_3_seeds(self):
        replay = replay_binary()
        self.assertTrue(os.access(replay, os.X_OK), "no binloc_replay at %s: build binloc_replay_cli" % replay)
        with tempfile.TemporaryDirectory() as tmp:
            for seed in (1, 3, 4):
                out = os.path.join(tmp, str(seed))
                truth = scene.render_scene("paper", seed, out, os.path.join(tmp, "cache"))
                est = os.path.join(out, "est.csv")
                subprocess.run([replay, "--wav", os.path.join(out, "scene.wav"), "--trajectory",
                                os.path.join(out, "traj.csv"), "--out", est], check=True, capture_output=True)
                r = score.score(truth, score.read_est(est))
                self.assertLess(r["az_err_deg"], 2.0, r)
                self.assertLess(abs(r["range_err_rel"]), 0.05, r)
                self.assertTrue(r["front_back_ok"], r)
                self.assertFalse(r["confidently_wrong"], r)


if __name__ == "__main__":
    unittest.main()
