"""Heads other than KEMAR, written as SimpleFreeFieldHRIR SOFA files (for the renderer and for
binloc_replay --hrtf), on the KEMAR file's own grid (710 directions, 44.1 kHz, 512 taps).

- sphere: a rigid sphere of radius 8.75 cm with the ears at +-90 deg azimuth, the analytic
  far-field solution (Rayleigh's series as in Duda & Martens, JASA 104(5) 1998, eq. 7 with the
  source at infinity), the free field at the head centre as reference, 40 samples of bulk delay;
  no pinna, no torso: no spectral front/back cue.
- kemar_scaled: KEMAR geometrically scaled by a factor s: H_s(f) = H(s f), i.e. every response
  stretched in time by s (a 10% larger head has 10% larger interaural delays and its pinna
  notches 10% lower).

The files are copies of the KEMAR SOFA file with Data.IR overwritten through h5py, which keeps the
file's netCDF layout (what libmysofa reads); the same edit test_hrtf_set uses.
"""
import os
import shutil

import h5py
import numpy as np
import scipy.special

from hrir import read_sofa, resample

KEMAR = "/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa"
SPHERE_RADIUS = 0.0875  # m
SPHERE_BULK_DELAY = 40  # samples
C_SOUND = 343.0


def sphere_transfer(mu, cos_theta, terms=None):
    """Far-field pressure on a rigid sphere relative to the free field at its centre, at
    normalised frequencies mu = 2 pi f a / c (> 0) and angles theta between the source direction
    and the ear: (1 / mu^2) sum_m (-i)^(m-1) (2m + 1) P_m(cos theta) / h_m'(mu) with h_m = j_m - i y_m,
    conjugated to the e^{+i 2 pi f t} convention of numpy's FFT (checked: the ipsilateral ear leads)."""
    mu = np.asarray(mu, dtype=float)
    out = np.zeros((len(mu), len(cos_theta)), dtype=complex)
    for i, x in enumerate(mu):
        n = terms or int(x + 25)
        m = np.arange(n)
        dh = scipy.special.spherical_jn(m, x, derivative=True) - 1j * scipy.special.spherical_yn(m, x, derivative=True)
        p = np.array([scipy.special.eval_legendre(k, cos_theta) for k in m])  # [n, D]
        coef = (-1j) ** (m - 1) * (2 * m + 1) / dh
        out[i] = (coef[:, None] * p).sum(axis=0) / x ** 2
    return out


def sphere_hrirs(pos, fs, taps, radius=SPHERE_RADIUS):
    """[M, 2, taps] responses of the sphere at the SOFA positions pos (az deg, el deg)."""
    az, el = np.radians(pos[:, 0]), np.radians(pos[:, 1])
    u_y = np.cos(el) * np.sin(az)  # the source direction's component along the left ear's axis
    nfft = 4 * taps
    f = np.fft.rfftfreq(nfft, 1.0 / fs)
    mu = 2 * np.pi * f[1:] * radius / C_SOUND
    spec = np.ones((len(f), len(pos), 2), dtype=complex)
    for ear, cos_theta in ((0, -u_y), (1, u_y)):
        spec[1:, :, ear] = sphere_transfer(mu, cos_theta)
    spec *= np.exp(-2j * np.pi * f * SPHERE_BULK_DELAY / fs)[:, None, None]
    spec *= (0.5 + 0.5 * np.cos(np.pi * f / f[-1]))[:, None, None] ** 0.5  # taper to Nyquist
    ir = np.fft.irfft(spec, nfft, axis=0)[:taps]  # [taps, M, 2]
    fade = np.ones(taps)
    fade[-64:] = 0.5 + 0.5 * np.cos(np.pi * np.arange(64) / 64)
    return np.transpose(ir, (1, 2, 0)) * fade


def kemar_scaled_hrirs(ir, scale):
    """KEMAR's responses stretched in time by `scale`, cut or padded to their length."""
    x = resample(ir, scale)
    taps = ir.shape[-1]
    x = x[..., :taps] if x.shape[-1] >= taps else np.pad(x, [(0, 0), (0, 0), (0, taps - x.shape[-1])])
    return x / scale  # H_s(f) = H(s f): the stretch keeps the response's gain


def write_like_kemar(path, ir):
    """A copy of the KEMAR SOFA file with Data.IR replaced by ir [710, 2, 512]."""
    tmp = path + ".%d.tmp" % os.getpid()
    shutil.copy(KEMAR, tmp)
    with h5py.File(tmp, "r+") as f:
        if f["Data.IR"].shape != ir.shape:
            raise ValueError(f"{path}: responses of shape {ir.shape}, the KEMAR file holds {f['Data.IR'].shape}")
        f["Data.IR"][...] = ir
    os.replace(tmp, path)


def head_sofa(name, cache):
    """Path of the SOFA file of head `name` (kemar, sphere, kemar_scaled_<s>), made once in cache."""
    if name == "kemar":
        return KEMAR
    os.makedirs(cache, exist_ok=True)
    path = os.path.join(cache, name + ".sofa")
    if os.path.exists(path):
        return path
    ir, pos, fs = read_sofa(KEMAR)
    if name == "sphere":
        new = sphere_hrirs(pos, fs, ir.shape[-1])
    elif name.startswith("kemar_scaled_"):
        new = kemar_scaled_hrirs(ir, float(name[len("kemar_scaled_"):]))
    else:
        raise ValueError(f"unknown head '{name}' (kemar, sphere, kemar_scaled_<factor>)")
    write_like_kemar(path, new)
    return path
