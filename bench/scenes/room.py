"""3-D shoebox rooms (floor, ceiling, four walls) for the scenes, from pyroomacoustics.

Method (the convolve-each-image-source option of issue #18, not pyroomacoustics' SOFA
directivity, because the head moves): pyroomacoustics' image-source model gives the positions and
wall damping of the source's images up to EARLY_ORDER (7 in 3-D: the direct path, the floor,
the ceiling and the four walls); each is rendered as a point
source by render.render_point, with the HRIR of its arrival direction in the moving head's frame
at any elevation, its own delay and 1/r spreading. Everything later comes from pyroomacoustics'
hybrid simulation (image sources plus ray tracing) for an omnidirectional receiver at the head's
starting position, minus its image-source part of the same order: that remainder's energy
envelope drives DIFFUSE_DIRECTIONS independent Gaussian noises, each filtered by the HRIR of one
direction of a Fibonacci sphere and divided by sqrt(DIFFUSE_DIRECTIONS), which gives the late
tail the interaural coherence of a diffuse field on this head. The tail is static in the head
frame (a diffuse field is the same from every orientation). Walls: Sabine absorption from
pyroomacoustics.inverse_sabine for the target RT60, frequency independent, no air absorption.
"""
import numpy as np
import pyroomacoustics as pra

from directions import fibonacci_sphere

EARLY_ORDER = 1
DIFFUSE_DIRECTIONS = 48
ENVELOPE_S = 0.005  # smoothing of the tail's energy envelope


class Room:
    def __init__(self, dims, rt60, source, receiver, fs):
        self.dims, self.rt60, self.fs = list(dims), rt60, fs
        absorption, _ = pra.inverse_sabine(rt60, dims)
        self.absorption = absorption
        ism = self._room(source, receiver, False)
        hybrid = self._room(source, receiver, True)
        images = ism.sources[0]
        self.images = images.images.T.copy()  # [I, 3] world positions, the source itself included
        self.damping = images.damping[0].copy()  # amplitude factor of each image (walls' reflection)
        self.orders = images.orders.copy()
        h_ism, h_all = ism.rir[0][0], hybrid.rir[0][0]
        late = h_all.copy()
        late[:len(h_ism)] -= h_ism
        # pyroomacoustics delays its responses by half its fractional-delay filter
        self.late = late[pra.constants.get("frac_delay_length") // 2:]
        d = np.linalg.norm(np.asarray(source) - np.asarray(receiver))
        e_direct = 1.0 / d ** 2  # pyroomacoustics' direct path has amplitude 1/r
        self.drr_db = float(10 * np.log10(e_direct / (np.sum(h_all ** 2) - e_direct)))

    def _room(self, source, receiver, ray_tracing):
        room = pra.ShoeBox(self.dims, fs=int(self.fs), materials=pra.Material(self.absorption), max_order=EARLY_ORDER,
                           ray_tracing=ray_tracing, air_absorption=False)
        room.add_source(list(source))
        room.add_microphone(list(receiver))
        if ray_tracing:
            room.set_ray_tracing(receiver_radius=0.5, n_rays=10000, energy_thres=1e-7)
        room.compute_rir()
        return room

    def diffuse_tail(self, hrirs, rng):
        """[T, 2] binaural late tail (see the module's comment)."""
        n = len(self.late)
        w = max(1, int(ENVELOPE_S * self.fs))
        env = np.convolve(self.late ** 2, np.ones(w) / w, mode="same")
        az, el = fibonacci_sphere(DIFFUSE_DIRECTIONS)
        irs = hrirs.impulse_responses(az, el, np.zeros(DIFFUSE_DIRECTIONS))[..., :hrirs.taps + 64]  # [D, 2, L]
        noise = rng.standard_normal((DIFFUSE_DIRECTIONS, n)) * np.sqrt(env / DIFFUSE_DIRECTIONS)
        L = irs.shape[-1]
        nfft = int(2 ** np.ceil(np.log2(n + L)))
        spec = np.fft.rfft(noise, nfft)[:, None, :] * np.fft.rfft(irs, nfft)
        return np.fft.irfft(spec.sum(axis=0), nfft)[:, :n + L - 1].T
