"""Compiled checks of user rotations (numba): orthonormality, handedness, and the nearest exact rotation."""

import math

import numpy as np
from numba import njit

POLAR_ITERATIONS = 6  # Newton on the polar factor converges quadratically: 1e-3 -> 1e-16 in 3 steps


@njit(cache=True, nogil=True)
def project_rotations(r, out, deviation, determinant):
    """For each 3x3 block of r (N, 3, 3): max |R^T R - I| into ``deviation``, det R into ``determinant``, and
    the orthogonal polar factor of R (the nearest rotation, as U V^T of the SVD) into ``out``, by Newton's
    iteration X <- (X + X^-T) / 2 (valid for det > 0; callers reject the rest)."""
    for n in range(r.shape[0]):
        worst = 0.0
        for i in range(3):
            for j in range(3):
                dot = r[n, 0, i] * r[n, 0, j] + r[n, 1, i] * r[n, 1, j] + r[n, 2, i] * r[n, 2, j]
                worst = max(worst, abs(dot - (1.0 if i == j else 0.0)))
        deviation[n] = worst
        x = r[n].copy()
        det = (
            x[0, 0] * (x[1, 1] * x[2, 2] - x[1, 2] * x[2, 1])
            - x[0, 1] * (x[1, 0] * x[2, 2] - x[1, 2] * x[2, 0])
            + x[0, 2] * (x[1, 0] * x[2, 1] - x[1, 1] * x[2, 0])
        )
        determinant[n] = det
        if not det > 0.0 or not math.isfinite(det):
            out[n] = x
            continue
        for _ in range(POLAR_ITERATIONS):
            # X^-T = cofactor(X) / det(X)
            c00 = x[1, 1] * x[2, 2] - x[1, 2] * x[2, 1]
            c01 = x[1, 2] * x[2, 0] - x[1, 0] * x[2, 2]
            c02 = x[1, 0] * x[2, 1] - x[1, 1] * x[2, 0]
            c10 = x[0, 2] * x[2, 1] - x[0, 1] * x[2, 2]
            c11 = x[0, 0] * x[2, 2] - x[0, 2] * x[2, 0]
            c12 = x[0, 1] * x[2, 0] - x[0, 0] * x[2, 1]
            c20 = x[0, 1] * x[1, 2] - x[0, 2] * x[1, 1]
            c21 = x[0, 2] * x[1, 0] - x[0, 0] * x[1, 2]
            c22 = x[0, 0] * x[1, 1] - x[0, 1] * x[1, 0]
            d = x[0, 0] * c00 + x[0, 1] * c01 + x[0, 2] * c02
            x[0, 0], x[0, 1], x[0, 2] = 0.5 * (x[0, 0] + c00 / d), 0.5 * (x[0, 1] + c01 / d), 0.5 * (x[0, 2] + c02 / d)
            x[1, 0], x[1, 1], x[1, 2] = 0.5 * (x[1, 0] + c10 / d), 0.5 * (x[1, 1] + c11 / d), 0.5 * (x[1, 2] + c12 / d)
            x[2, 0], x[2, 1], x[2, 2] = 0.5 * (x[2, 0] + c20 / d), 0.5 * (x[2, 1] + c21 / d), 0.5 * (x[2, 2] + c22 / d)
        out[n] = x


# Codes of check_poses, per pose.
POSE_OK, POSE_NOT_FINITE, POSE_LAST_ROW, POSE_NOT_ORTHONORMAL, POSE_REFLECTION, POSE_TOO_FAR = 0, 1, 2, 3, 4, 5


@njit(cache=True, nogil=True)
def check_poses(poses, tolerance, max_position, out, codes, deviation):
    """Validate homogeneous transforms (N, 4, 4) in one pass: finite, last row [0, 0, 0, 1] (to 1e-9),
    translation components within ``max_position``, rotation block orthonormal to ``tolerance`` and proper; ``out``
    gets the pose with its rotation replaced by the nearest exact one. ``codes`` (N,) says what failed first,
    ``deviation`` (N,) the orthonormality error."""
    n = poses.shape[0]
    rotation = poses[:, :3, :3].copy()
    projected = np.empty_like(rotation)
    determinant = np.empty(n)
    finite = np.ones(n, dtype=np.bool_)
    for k in range(n):
        for i in range(4):
            for j in range(4):
                if not math.isfinite(poses[k, i, j]):
                    finite[k] = False
        if not finite[k]:
            for i in range(3):
                for j in range(3):
                    rotation[k, i, j] = 0.0
            rotation[k, 0, 0] = rotation[k, 1, 1] = rotation[k, 2, 2] = 1.0
    project_rotations(rotation, projected, deviation, determinant)
    for k in range(n):
        out[k] = poses[k]
        out[k, :3, :3] = projected[k]
        if not finite[k]:
            codes[k] = POSE_NOT_FINITE
        elif (
            abs(poses[k, 3, 0]) > 1e-9
            or abs(poses[k, 3, 1]) > 1e-9
            or abs(poses[k, 3, 2]) > 1e-9
            or abs(poses[k, 3, 3] - 1.0) > 1e-9
        ):
            codes[k] = POSE_LAST_ROW
        elif max(abs(poses[k, 0, 3]), abs(poses[k, 1, 3]), abs(poses[k, 2, 3])) > max_position:
            codes[k] = POSE_TOO_FAR
        elif deviation[k] > tolerance:
            codes[k] = POSE_NOT_ORTHONORMAL
        elif determinant[k] < 0.0:
            codes[k] = POSE_REFLECTION
        else:
            codes[k] = POSE_OK


@njit(cache=True, nogil=True)
def quaternions_of(r, out):
    """Unit quaternions ``[w, x, y, z]`` (w >= 0) of rotation matrices r (N, 3, 3) into ``out`` (N, 4), by
    Shepperd's method: the largest of the four candidate denominators keeps the division well conditioned."""
    for n in range(r.shape[0]):
        m = r[n]
        trace = m[0, 0] + m[1, 1] + m[2, 2]
        if trace >= m[0, 0] and trace >= m[1, 1] and trace >= m[2, 2]:
            s = 2.0 * math.sqrt(1.0 + m[0, 0] + m[1, 1] + m[2, 2])  # this order: the same bits as numpy's form
            w, x, y, z = 0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
        elif m[0, 0] >= m[1, 1] and m[0, 0] >= m[2, 2]:
            s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
            w, x, y, z = (m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
        elif m[1, 1] >= m[2, 2]:
            s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
            w, x, y, z = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s
        else:
            s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
            w, x, y, z = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s
        sign = -1.0 if w < 0.0 else 1.0
        out[n, 0], out[n, 1], out[n, 2], out[n, 3] = sign * w, sign * x, sign * y, sign * z
