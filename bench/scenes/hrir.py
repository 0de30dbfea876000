"""HRIRs of a SimpleFreeFieldHRIR SOFA file at any direction, for the scene renderer.

Interpolation (independent of binloc's own, which only reads the horizontal ring): every measured
HRIR is split into its onset delay (first crossing of 20% of the peak of the 16x upsampled
response, per ear) and the delay-aligned remainder (the response advanced so that its onset sits
at ALIGN samples). A direction (azimuth, elevation) takes the two measured elevation rings around
it and, on each, the two measured azimuths around it: four neighbours, bilinear weights. Delays
and aligned spectra are blended separately with those weights, and the blended delay is put back
as a linear phase, so that interaural delays are interpolated as delays, not as comb filters.
Measured directions are reproduced exactly. Coordinates: SOFA's (azimuth counter-clockwise from
the front, elevation up, degrees), i.e. the head frame's atan2(y, x); receiver 0 is the left ear.
"""
import h5py
import numpy as np
import scipy.signal
import scipy.sparse

ALIGN = 32  # samples: where the aligned remainders have their onset (room for sinc tails before it)


def read_sofa(path):
    """(ir [M, 2, L], source positions [M, 3] (az deg, el deg, r m), sample rate) of a SOFA file."""
    with h5py.File(path, "r") as f:
        conventions = f.attrs.get("SOFAConventions", b"")
        if conventions not in (b"SimpleFreeFieldHRIR", "SimpleFreeFieldHRIR"):
            raise ValueError(f"{path}: SOFAConventions is {conventions!r}; the renderer needs SimpleFreeFieldHRIR")
        ir = np.asarray(f["Data.IR"][:], dtype=float)
        pos = np.asarray(f["SourcePosition"][:], dtype=float)
        fs = float(np.asarray(f["Data.SamplingRate"][:]).ravel()[0])
        units = f["SourcePosition"].attrs.get("Type", b"spherical")
    if units not in (b"spherical", "spherical"):
        raise ValueError(f"{path}: SourcePosition is {units!r}; the renderer reads spherical positions only")
    return ir, pos, fs


def onset_delay(ir, up=16, fraction=0.2):
    """Onset of each response (last axis), in samples: first crossing of `fraction` of the peak
    of the `up`-times upsampled magnitude."""
    x = scipy.signal.resample_poly(ir, up, 1, axis=-1)
    a = np.abs(x)
    first = np.argmax(a >= fraction * a.max(axis=-1, keepdims=True), axis=-1)
    return first / up


class HrirSet:
    """A SOFA file's HRIRs, interpolated to any direction, as spectra of `nfft` points, at
    `sample_rate` (the rate the scene is rendered at: the responses are resampled to it)."""

    def __init__(self, path, sample_rate, nfft):
        ir, pos, fs = read_sofa(path)
        if abs(sample_rate / fs - 1.0) > 1e-9:
            ir = resample(ir, sample_rate / fs)
        self.path, self.fs, self.nfft = path, sample_rate, nfft
        if ir.shape[-1] + 2 * ALIGN > nfft // 2:
            raise ValueError(f"{path}: responses of {ir.shape[-1]} samples need nfft >= {2 * (ir.shape[-1] + 2 * ALIGN)}")
        self.taps = ir.shape[-1]
        self.delay = onset_delay(ir)  # [M, 2], samples
        f = np.fft.rfftfreq(nfft)  # cycles per sample
        spec = np.fft.rfft(ir, nfft, axis=-1)
        # single precision from here on: the scenes are written as float32, and it halves the cost
        self.aligned = (spec * np.exp(2j * np.pi * f * (self.delay[..., None] - ALIGN))).astype(np.complex64)  # [M, 2, F]
        self.freqs = f
        self.az = np.mod(pos[:, 0], 360.0)
        self.el = np.round(pos[:, 1], 6)
        self.rings = [(e, np.nonzero(self.el == e)[0]) for e in np.unique(self.el)]
        self.rings = [(e, idx[np.argsort(self.az[idx])]) for e, idx in self.rings]

    def weights(self, az_deg, el_deg):
        """Sparse [K, M] matrix of the bilinear weights of K directions over the M measurements."""
        az = np.mod(np.asarray(az_deg, dtype=float), 360.0)
        el = np.asarray(el_deg, dtype=float)
        ring_el = np.array([e for e, _ in self.rings])
        el = np.clip(el, ring_el[0], ring_el[-1])
        hi = np.clip(np.searchsorted(ring_el, el, side="left"), 1, len(ring_el) - 1)
        lo = hi - 1
        span = ring_el[hi] - ring_el[lo]
        w_hi = np.where(span > 0, (el - ring_el[lo]) / np.where(span > 0, span, 1.0), 0.0)
        rows, cols, vals = [], [], []
        k = np.arange(len(az))
        for ring_index, w_ring in ((lo, 1.0 - w_hi), (hi, w_hi)):
            for r in np.unique(ring_index):
                sel = ring_index == r
                idx = self.rings[r][1]
                ring_az = self.az[idx]
                if len(idx) == 1:  # a pole
                    rows.append(k[sel]); cols.append(np.full(sel.sum(), idx[0])); vals.append(w_ring[sel])
                    continue
                a = az[sel]
                j1 = np.searchsorted(ring_az, a, side="right") % len(idx)
                j0 = (j1 - 1) % len(idx)
                gap = np.mod(ring_az[j1] - ring_az[j0], 360.0)
                gap = np.where(gap == 0, 360.0, gap)
                t = np.mod(a - ring_az[j0], 360.0) / gap
                for j, w in ((j0, 1.0 - t), (j1, t)):
                    rows.append(k[sel]); cols.append(idx[j]); vals.append(w_ring[sel] * w)
        m = scipy.sparse.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                                    shape=(len(az), len(self.az)))
        return m

    def spectra(self, az_deg, el_deg, extra_delay=None):
        """[K, 2, F] spectra (nfft points) of the HRIRs at K directions, each delayed by
        `extra_delay` [K] samples (fractional allowed; >= ALIGN keeps the interpolation's sinc
        tails causal)."""
        w = self.weights(az_deg, el_deg)
        m, _, nf = self.aligned.shape
        a = (w @ self.aligned.reshape(m, -1)).reshape(-1, 2, nf)
        d = (w @ self.delay) - ALIGN
        if extra_delay is not None:
            d = d + np.asarray(extra_delay, dtype=float)[:, None]
        return a * phase_ramp(d, self.nfft, len(self.freqs))

    def impulse_responses(self, az_deg, el_deg, extra_delay):
        """[K, 2, nfft] time responses (see spectra)."""
        return np.fft.irfft(self.spectra(az_deg, el_deg, extra_delay).astype(complex), self.nfft, axis=-1)

    def max_delay(self):
        return float(self.delay.max())


def phase_ramp(d, nfft, bins, split=32):
    """exp(-2 pi i k d / nfft) for k = 0 .. bins-1, for every delay in d [...]: as the product of
    exp over k // split and k % split, 2 sqrt(bins) complex exponentials per delay instead of
    bins (the exponentials dominated the renderer's time)."""
    k = np.arange(bins)
    hi, lo = np.divmod(k, split)
    step = (-2j * np.pi * np.asarray(d)[..., None] / nfft).astype(np.complex64)
    coarse = np.exp(step * np.float32(split) * np.arange(hi[-1] + 1, dtype=np.float32))
    return coarse[..., hi] * np.exp(step * np.arange(split, dtype=np.float32))[..., lo]


def resample(x, ratio, axis=-1):
    """x at `ratio` times its sample rate (polyphase, the ratio as a fraction of small integers)."""
    from fractions import Fraction
    fr = Fraction(ratio).limit_denominator(1000)
    return scipy.signal.resample_poly(x, fr.numerator, fr.denominator, axis=axis)
