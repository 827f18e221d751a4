"""A deterministic, quasi-uniform set of hand orientations: the super-Fibonacci spiral on SO(3).

Alexa, "Super-Fibonacci Spirals: Fast, Low-Discrepancy Sampling of SO(3)", CVPR 2022, Algorithm 1: sample i of n
is the unit quaternion ``(r sin a, r cos a, R sin b, R cos b)`` with ``s = i + 1/2``, ``r = sqrt(s / n)``,
``R = sqrt(1 - s / n)``, ``a = 2 pi s / sqrt(2)``, ``b = 2 pi s / psi`` and psi the real root of
``psi^4 = psi + 4``. The same n always gives the same rotations, on every machine.
"""

from __future__ import annotations

import numpy as np

from swivel.errors import InvalidInputError, TooLargeError
from swivel.kinematics.rotations import FloatArray, quaternion_to_matrix

#: The positive real root of psi^4 = psi + 4 (Alexa 2022).
PSI = 1.533751168755204288118041
#: Most orientations per cell.
MAX_ORIENTATIONS = 4096
#: Orientations per cell by default.
DEFAULT_ORIENTATIONS = 32


def super_fibonacci(n: int) -> FloatArray:
    """``n`` unit quaternions ``[w, x, y, z]`` (w >= 0: q and -q are one rotation) spread evenly over SO(3)."""
    if not 1 <= n <= MAX_ORIENTATIONS:
        if n > MAX_ORIENTATIONS:
            raise TooLargeError("orientations", n, MAX_ORIENTATIONS)
        raise InvalidInputError(f"orientations must be at least 1, got {n}")
    s = np.arange(n) + 0.5
    r, big_r = np.sqrt(s / n), np.sqrt(1.0 - s / n)
    alpha, beta = 2.0 * np.pi * s / np.sqrt(2.0), 2.0 * np.pi * s / PSI
    # Alexa's (x, y, z, w) order, moved to Swivel's scalar-first convention.
    xyzw = np.stack([r * np.sin(alpha), r * np.cos(alpha), big_r * np.sin(beta), big_r * np.cos(beta)], axis=1)
    wxyz = np.roll(xyzw, 1, axis=1)
    wxyz *= np.where(wxyz[:, :1] < 0, -1.0, 1.0)
    return np.asarray(wxyz / np.linalg.norm(wxyz, axis=1, keepdims=True))


def rotations(quaternions: FloatArray) -> FloatArray:
    """Rotation matrices (n, 3, 3) of unit quaternions (n, 4) ``[w, x, y, z]``."""
    return np.asarray(quaternion_to_matrix(quaternions))
