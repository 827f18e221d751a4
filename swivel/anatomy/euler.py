"""Elementary rotations and the three Euler sequences of the anatomical angles, vectorised over batches.

All sequences are intrinsic (each rotation about an axis of the frame the previous ones produced), which is how
ISB (Wu et al. 2005) and OpenSim's CustomJoint compose them: ``R = R_1(a) R_2(b) R_3(c)``.

* Y-X-Y (thoracohumeral, ISB): the middle angle is returned in [-pi, 0] (ISB elevation is its negative).
* Y-Z-X (forearm rotation, wrist flexion, wrist deviation in ISB's order): the middle angle in [-pi/2, pi/2].
* Y-X-Z (forearm rotation, deviation, flexion in MoBL-ARMS's order): the middle angle in [-pi/2, pi/2].

At a gimbal (|sin| or |cos| of the middle angle below :data:`GIMBAL_TOLERANCE`) the first and last axes coincide
and only a combination is defined: the first angle is then 0 (Y-X-Y) or the last one is (Y-Z-X, Y-X-Z).
"""

from __future__ import annotations

import numpy as np

from swivel.kinematics.rotations import FloatArray

#: |sin| (Y-X-Y) or |cos| (Y-Z-X, Y-X-Z) of the middle angle below which the sequence counts as a gimbal.
GIMBAL_TOLERANCE = 1e-9


def rotations(axis: str, angle: FloatArray) -> FloatArray:
    """Rotations (N, 3, 3) about ``axis`` ('x', 'y' or 'z') by ``angle`` (N,) [rad]."""
    c, s = np.cos(angle), np.sin(angle)
    out = np.zeros((*np.shape(angle), 3, 3))
    i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]
    k = 3 - i - j
    out[..., k, k] = 1.0
    out[..., i, i] = c
    out[..., j, j] = c
    out[..., i, j] = -s
    out[..., j, i] = s
    return out


def compose(sequence: str, angles: FloatArray) -> FloatArray:
    """``R_1(a) R_2(b) R_3(c)`` (N, 3, 3) for a three-letter ``sequence`` and ``angles`` (N, 3) [rad]."""
    angles = np.asarray(angles, dtype=float)
    out = rotations(sequence[0], angles[..., 0])
    for axis, column in zip(sequence[1:], (1, 2), strict=True):
        out = out @ rotations(axis, angles[..., column])
    return out


def decompose_yxy(r: FloatArray) -> tuple[FloatArray, np.ndarray]:
    """Angles (N, 3) of ``R = Ry(a) Rx(b) Ry(c)`` with b in [-pi, 0], and the gimbal mask (N,)."""
    sin_b = -np.hypot(r[..., 0, 1], r[..., 2, 1])
    b = np.arctan2(sin_b, r[..., 1, 1])
    gimbal = -sin_b < GIMBAL_TOLERANCE
    a = np.where(gimbal, 0.0, np.arctan2(-r[..., 0, 1], -r[..., 2, 1]))
    c = np.where(gimbal, np.arctan2(r[..., 0, 2], r[..., 0, 0]), np.arctan2(-r[..., 1, 0], r[..., 1, 2]))
    return np.stack([a, b, c], axis=-1), gimbal


def decompose_yzx(r: FloatArray) -> tuple[FloatArray, np.ndarray]:
    """Angles (N, 3) of ``R = Ry(a) Rz(b) Rx(c)`` with b in [-pi/2, pi/2], and the gimbal mask (N,)."""
    cos_b = np.hypot(r[..., 1, 1], r[..., 1, 2])
    b = np.arctan2(r[..., 1, 0], cos_b)
    gimbal = cos_b < GIMBAL_TOLERANCE
    a = np.where(gimbal, np.arctan2(r[..., 0, 2], r[..., 2, 2]), np.arctan2(-r[..., 2, 0], r[..., 0, 0]))
    c = np.where(gimbal, 0.0, np.arctan2(-r[..., 1, 2], r[..., 1, 1]))
    return np.stack([a, b, c], axis=-1), gimbal


def decompose_yxz(r: FloatArray) -> tuple[FloatArray, np.ndarray]:
    """Angles (N, 3) of ``R = Ry(a) Rx(b) Rz(c)`` with b in [-pi/2, pi/2], and the gimbal mask (N,)."""
    cos_b = np.hypot(r[..., 1, 0], r[..., 1, 1])
    b = np.arctan2(-r[..., 1, 2], cos_b)
    gimbal = cos_b < GIMBAL_TOLERANCE
    a = np.where(gimbal, np.arctan2(-r[..., 2, 0], r[..., 0, 0]), np.arctan2(r[..., 0, 2], r[..., 2, 2]))
    c = np.where(gimbal, 0.0, np.arctan2(r[..., 1, 0], r[..., 1, 1]))
    return np.stack([a, b, c], axis=-1), gimbal
