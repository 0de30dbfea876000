"""Emitted signals of the scenes: the paper's band noise, espeak-ng speech, babble voices.

Every signal is returned at unit mean power over the time it is on; the renderer sets levels at
the ears. Speech comes from espeak-ng (Debian) saying bench/speech.txt, the sentence make bench's
stage-1 frames use; babble voices are espeak-ng's other voices and pitches on the same text,
made once and cached in the cache folder.
"""
import os
import subprocess

import numpy as np
import scipy.io.wavfile
import scipy.signal

from hrir import resample

SPEECH_TEXT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "speech.txt")
# (voice, pitch 0-99, words per minute) of the babble talkers: espeak-ng's variants of English.
BABBLE_VOICES = [("en", 40, 160), ("en+f3", 60, 170), ("en+m3", 30, 150), ("en-us", 50, 175),
                 ("en+f2", 70, 155), ("en+m7", 20, 165), ("en-gb-x-rp", 45, 180), ("en+f4", 65, 145)]


def band_noise(n, fs, rng, low=500.0, high=1500.0):
    """Gaussian white noise through a 4th-order Butterworth band-pass (low..high Hz)."""
    sos = scipy.signal.butter(4, [low, high], btype="bandpass", fs=fs, output="sos")
    x = scipy.signal.sosfilt(sos, rng.standard_normal(n + 4096))[4096:]
    return x / np.sqrt(np.mean(x * x))


def espeak(cache, fs, voice="en", pitch=50, speed=175, text_file=SPEECH_TEXT):
    """espeak-ng's rendering of text_file at fs, unit mean power over its voiced part (cached)."""
    os.makedirs(cache, exist_ok=True)
    path = os.path.join(cache, f"espeak_{voice}_{pitch}_{speed}_{int(fs)}.npy")
    if os.path.exists(path):
        return np.load(path)
    wav = path[:-4] + ".%d.wav" % os.getpid()
    subprocess.run(["espeak-ng", "-v", voice, "-p", str(pitch), "-s", str(speed), "-w", wav, "-f", text_file],
                   check=True, capture_output=True)
    rate, x = scipy.io.wavfile.read(wav)
    x = x.astype(float)
    if x.ndim > 1:
        x = x[:, 0]
    x = resample(x, fs / rate)
    x /= np.sqrt(np.mean(x[voiced(x, fs)] ** 2))
    os.remove(wav)
    np.save(path[:-4] + ".%d.npy" % os.getpid(), x)
    os.replace(path[:-4] + ".%d.npy" % os.getpid(), path)  # atomic: parallel workers share the cache
    return x


def voiced(x, fs, frame_s=0.02, floor_db=-30.0):
    """Mask of the samples in 20 ms frames within 30 dB of the loudest frame."""
    n = int(frame_s * fs)
    frames = len(x) // n
    p = np.mean(x[:frames * n].reshape(frames, n) ** 2, axis=1)
    on = p > p.max() * 10 ** (floor_db / 10)
    mask = np.zeros(len(x), dtype=bool)
    mask[:frames * n] = np.repeat(on, n)
    return mask


def looped(x, n, rng):
    """n samples of x repeated end to end, from a random start."""
    start = int(rng.integers(len(x)))
    reps = (start + n) // len(x) + 1
    return np.tile(x, reps)[start:start + n]


def speech(n, fs, rng, cache):
    return looped(espeak(cache, fs), n, rng)


def babble_voice(k, n, fs, rng, cache):
    voice, pitch, speed = BABBLE_VOICES[k % len(BABBLE_VOICES)]
    return looped(espeak(cache, fs, voice, pitch, speed), n, rng)


def gate(x, fs, on_until_s, ramp_s=0.005):
    """x switched off at on_until_s with a raised-cosine ramp of ramp_s."""
    t = np.arange(len(x)) / fs
    g = np.clip((on_until_s - t) / ramp_s, 0.0, 1.0)
    return x * (0.5 - 0.5 * np.cos(np.pi * g))
