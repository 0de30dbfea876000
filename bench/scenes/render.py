"""Time-varying binaural rendering of point sources around a moving head.

Block scheme: the output is cut into blocks of HOP samples; block k is rendered over two hops
centred on k HOP with the HRIR pair and the propagation delay of the source's direction and
distance in the head frame at that time, then weighted by a periodic Hann window of two hops,
whose shifted copies add to one: each output sample is a cross-fade of the renderings of the two
blocks around it (HOP = 512 samples, 11.6 ms at 44.1 kHz: 0.2 deg of head turn at 0.26 rad/s).
Within a block the filter is fixed; the propagation delay r/c (integer part by indexing,
fractional part as a linear phase), the spherical spreading 1/r (1 m reference) and the HRIR
(hrir.HrirSet, far field, any elevation) follow the head. Each block is one FFT convolution of
NFFT points with the segment of the emitted signal it needs.
"""
import numpy as np

from hrir import ALIGN

C_SOUND = 343.0  # m/s
HOP = 512
FILTER_SPAN = 1024  # samples a block's filter may occupy: ALIGN + onset + HRIR taps + sinc tails
NFFT = 2048
CHUNK = 128  # blocks per vectorised batch


def pre_roll(max_distance_m, fs):
    """Samples of emitted signal needed before t = 0 for sources up to max_distance_m away."""
    return int(np.ceil(max_distance_m / C_SOUND * fs)) + FILTER_SPAN + 2 * HOP + ALIGN


def emitted_length(n_out, pre):
    """Samples of emitted signal render_point reads for n_out output samples."""
    return pre + n_out + 3 * HOP


def direction(rel):
    """(azimuth deg, elevation deg, distance m) of head-frame vectors rel [..., 3]."""
    horiz = np.hypot(rel[..., 0], rel[..., 1])
    return (np.degrees(np.arctan2(rel[..., 1], rel[..., 0])), np.degrees(np.arctan2(rel[..., 2], horiz)),
            np.sqrt(horiz ** 2 + rel[..., 2] ** 2))


def head_frame(trajectory, t, point, ear_height):
    """[K, 3] head-frame vectors (x forward, y left, z up; origin between the ears) of a world
    point (x, y, z) at times t."""
    xh, yh = trajectory.in_head_frame(t, point)
    return np.stack([xh, yh, np.full_like(xh, point[2] - ear_height)], axis=-1)


def render_point(hrirs, emitted, pre, rel, gain=1.0, n_out=None):
    """Ear signals [n_out, 2] of one point source.

    emitted: the emitted signal, emitted[pre + n] = s(n) (pre from pre_roll); rel: [K, 3] its
    head-frame position at the block centres k HOP / fs, k = 0 .. K-1 (K >= n_out / HOP + 2);
    gain: amplitude at 1 m (times 1 m / r).
    """
    fs = hrirs.fs
    n_blocks = rel.shape[0]
    n_out = n_out if n_out is not None else (n_blocks - 2) * HOP
    if n_blocks < n_out // HOP + 2:
        raise ValueError("render_point: %d positions for %d output samples; need %d" % (n_blocks, n_out, n_out // HOP + 2))
    az, el, r = direction(rel)
    delay = r / C_SOUND * fs
    shift = np.floor(delay).astype(int) - ALIGN  # by indexing; the rest (>= ALIGN) as a phase
    amp = gain / np.maximum(r, 0.05)
    seg = 2 * HOP + FILTER_SPAN - 1
    window = (0.5 - 0.5 * np.cos(2 * np.pi * np.arange(2 * HOP) / (2 * HOP))).astype(np.float32)
    emitted = np.asarray(emitted, dtype=np.float32)  # single precision: see hrir.HrirSet
    out = np.zeros((n_blocks + 1, HOP, 2), dtype=np.float32)  # out[1 + n // HOP, n % HOP] is output sample n
    offsets = np.arange(seg)
    for k0 in range(0, n_blocks, CHUNK):
        k = np.arange(k0, min(k0 + CHUNK, n_blocks))
        start = pre + (k - 1) * HOP - (FILTER_SPAN - 1) - shift[k]
        if start.min() < 0 or start.max() + seg > len(emitted):
            raise ValueError("render_point: the emitted signal is too short for these delays")
        x = emitted[start[:, None] + offsets]
        spec = hrirs.spectra(az[k], el[k], delay[k] - shift[k]) * amp[k, None, None].astype(np.float32)
        y = np.fft.irfft(np.fft.rfft(x, NFFT)[:, None, :] * spec, NFFT)[..., FILTER_SPAN - 1:FILTER_SPAN - 1 + 2 * HOP]
        y = np.transpose(y * window, (0, 2, 1))  # [blocks, 2 HOP, ears]
        out[k[0]:k[-1] + 1] += y[:, :HOP]  # block k covers hops k and k + 1 of out
        out[k[0] + 1:k[-1] + 2] += y[:, HOP:]
    return out.reshape(-1, 2)[HOP:HOP + n_out].astype(float)


def block_times(n_out, fs):
    """Centre times of the blocks render_point needs for n_out output samples."""
    return np.arange(n_out // HOP + 2) * HOP / fs
