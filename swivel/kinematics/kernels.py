"""Compiled (numba) inner loops of the kinematics: small fixed-size linear algebra and forward kinematics.

Scalar loops over batches, compiled once and cached on disk (``cache=True``); the Python modules around
them own validation, shapes and documentation.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from swivel.kinematics.rotations import axis_rotation_entries, rotation_angle_of_parts

#: Rodrigues' formula compiled (the definition is ``swivel.kinematics.rotations.axis_rotation_entries``).
axis_rotation_kernel = njit(cache=True, inline="always")(axis_rotation_entries)
#: The rotation angle compiled (the definition is ``swivel.kinematics.rotations.rotation_angle_of_parts``).
rotation_angle_kernel = njit(cache=True, inline="always")(rotation_angle_of_parts)

# ----------------------------------------------------------------------------------------- 3-vectors


@njit(cache=True, inline="always")
def dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(cache=True, inline="always")
def cross3(a, b, out):
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]


@njit(cache=True, inline="always")
def normalize3(v):
    norm = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    v[0] /= norm
    v[1] /= norm
    v[2] /= norm
    return norm


@njit(cache=True, inline="always")
def remove_component(v, unit):
    """v <- v - (v . unit) unit."""
    c = dot3(v, unit)
    v[0] -= c * unit[0]
    v[1] -= c * unit[1]
    v[2] -= c * unit[2]


@njit(cache=True, inline="always")
def reference_direction_into(m_hat, up, fallback, parallel_tolerance, k_hat):
    """k_hat <- the swivel angle's reference direction: ``up`` projected normal to the unit ``m_hat`` (S -> W),
    or ``fallback`` projected likewise when that is shorter than ``parallel_tolerance``; unit length.

    The compiled form of ``swivel.kinematics.swivel_angle.reference_direction`` (the convention is written
    there). Returns whether the fallback was used.
    """
    k_hat[:] = up
    remove_component(k_hat, m_hat)
    used_fallback = math.sqrt(dot3(k_hat, k_hat)) < parallel_tolerance
    if used_fallback:
        k_hat[:] = fallback
        remove_component(k_hat, m_hat)
    normalize3(k_hat)
    remove_component(k_hat, m_hat)  # second pass: normal to m_hat to round-off
    normalize3(k_hat)
    return used_fallback


# ----------------------------------------------------------------------------------------- 3x3 and 4x4


@njit(cache=True, inline="always")
def matmul3(a, b, out):
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]


@njit(cache=True, inline="always")
def matmul3_tn(a, b, out):
    """out = a^T b."""
    for i in range(3):
        for j in range(3):
            out[i, j] = a[0, i] * b[0, j] + a[1, i] * b[1, j] + a[2, i] * b[2, j]


@njit(cache=True, inline="always")
def rotate_z_columns(m, angle):
    """m <- m @ Rz(angle) for a 3x3 or 4x4 m (only the first two columns change)."""
    c, s = math.cos(angle), math.sin(angle)
    for i in range(m.shape[0]):
        x, y = m[i, 0], m[i, 1]
        m[i, 0] = c * x + s * y
        m[i, 1] = c * y - s * x


# nogil (here and below): no Python objects inside, so a worker thread running a large batch releases the
# GIL and the server's event loop keeps answering.
@njit(cache=True, nogil=True)
def chain_pose(q, fused, offsets, out, frames, frame_rows, tmp):
    """Hand pose ``out`` (4x4) of one configuration; joint frames J_k for k in ``frame_rows`` into ``frames``.

    ``tmp`` is a 4x4 work buffer. Only the top three rows are multiplied: the last row stays [0, 0, 0, 1].
    """
    out[:, :] = fused[0]
    for joint in range(q.shape[0]):
        rotate_z_columns(out, q[joint] + offsets[joint])
        for k in range(frame_rows.shape[0]):
            if frame_rows[k] == joint:
                frames[k, :, :] = out
        f = fused[joint + 1]
        for i in range(3):
            a0, a1, a2 = out[i, 0], out[i, 1], out[i, 2]
            for j in range(4):
                tmp[i, j] = a0 * f[0, j] + a1 * f[1, j] + a2 * f[2, j]
            tmp[i, 3] += out[i, 3]
        for i in range(3):
            for j in range(4):
                out[i, j] = tmp[i, j]


@njit(cache=True, nogil=True)
def forward_kinematics_batch(q, fused, offsets, frame_rows, poses, frames):
    """Hand poses (N, 4, 4) and selected joint frames (N, K, 4, 4) of configurations q (N, dof)."""
    tmp = np.empty((4, 4))
    for n in range(q.shape[0]):
        chain_pose(q[n], fused, offsets, poses[n], frames[n], frame_rows, tmp)


@njit(cache=True, inline="always")
def rotation_angle(a, b, r):
    """Angle [rad] of a^T b for 3x3 rotations (``rotation_angle_of_parts``). ``r`` is a 3x3 work buffer."""
    matmul3_tn(a, b, r)
    return rotation_angle_kernel(r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1], r[0, 0] + r[1, 1] + r[2, 2])
