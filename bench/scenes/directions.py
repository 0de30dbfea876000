"""Directions spread over the sphere: the diffuse tail's and the babble talkers'."""
import numpy as np


def fibonacci_sphere(n):
    """(azimuth deg, elevation deg) of n nearly uniform directions (a Fibonacci lattice)."""
    k = np.arange(n) + 0.5
    z = 1 - 2 * k / n
    az = np.degrees(np.mod(np.pi * (1 + 5 ** 0.5) * k, 2 * np.pi))
    return az, np.degrees(np.arcsin(z))
