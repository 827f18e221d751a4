"""Rotation helpers: elementary rotations, quaternions, validation of user rotations.

Quaternions are scalar-first ``[w, x, y, z]``. All functions accept batches with leading dimensions.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from swivel.errors import InvalidInputError
from swivel.kinematics.rotation_kernel import quaternions_of

FloatArray = NDArray[np.float64]

#: Largest accepted deviation of a user rotation from orthonormality (max |R^T R - I|, and | |q| - 1 |): admits
#: matrices printed to 4 decimals; the nearest exact rotation is used (residuals are measured against it).
ORTHONORMAL_TOLERANCE = 1e-3


def rot_x(angle: float) -> FloatArray:
    """Rotation matrix about +X by ``angle`` [rad]."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def axis_rotation_entries(x: Any, y: Any, z: Any, c: Any, s: Any) -> tuple[Any, ...]:
    """The nine entries, row by row, of the rotation about the unit axis (x, y, z) with cosine ``c`` and sine
    ``s`` of its angle (Rodrigues' formula). Plain arithmetic, the one definition of an axis rotation: numpy
    arrays give batches, CasADi symbols give the NLP's expressions, and ``swivel.kinematics.kernels`` compiles
    it for the numba kernels."""
    v = 1.0 - c
    return (
        c + x * x * v,
        x * y * v - z * s,
        x * z * v + y * s,
        y * x * v + z * s,
        c + y * y * v,
        y * z * v - x * s,
        z * x * v - y * s,
        z * y * v + x * s,
        c + z * z * v,
    )


def homogeneous(rotation: FloatArray | None = None, translation: FloatArray | None = None) -> FloatArray:
    """4x4 homogeneous transform from a 3x3 rotation and a 3-vector translation [m]."""
    transform = np.eye(4)
    if rotation is not None:
        transform[:3, :3] = rotation
    if translation is not None:
        transform[:3, 3] = translation
    return transform


def quaternion_to_matrix(quaternion: FloatArray) -> FloatArray:
    """Rotation matrices (..., 3, 3) from unit quaternions (..., 4) ``[w, x, y, z]``."""
    w, x, y, z = np.moveaxis(np.asarray(quaternion, dtype=float), -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=-1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=-1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1),
        ],
        axis=-2,
    )


def matrix_to_quaternion(rotation: FloatArray) -> FloatArray:
    """Unit quaternions ``[w, x, y, z]`` (w >= 0) from rotation matrices (..., 3, 3)."""
    r = np.ascontiguousarray(rotation, dtype=float)
    if r.shape[-2:] != (3, 3):
        raise ValueError(f"rotation matrices must have shape (..., 3, 3), got {r.shape}")
    flat = r.reshape(-1, 3, 3)
    q = np.empty((flat.shape[0], 4))
    quaternions_of(flat, q)
    return q.reshape(*r.shape[:-2], 4)


def rotation_angle_of_parts(sx: Any, sy: Any, sz: Any, trace: Any) -> Any:
    """The angle [rad] of a rotation R from its skew part ``(R21 - R12, R02 - R20, R10 - R01)`` and its trace:
    ``atan2(|s| / 2, (trace - 1) / 2)``, accurate near 0 and pi (arccos of the trace alone loses half the digits
    near 0). The one definition of a rotation angle: numpy arrays give batches (:func:`rotation_angle`) and
    ``swivel.kinematics.kernels`` compiles it for the numba kernels."""
    return np.arctan2(0.5 * np.sqrt(sx * sx + sy * sy + sz * sz), 0.5 * (trace - 1.0))


def rotation_angle(start: FloatArray, end: FloatArray) -> FloatArray:
    """Angle [rad] of the rotation from each ``start`` to each ``end`` (..., 3, 3), in [0, pi]: the angle of
    ``start^T end`` (:func:`rotation_angle_of_parts`)."""
    r = np.einsum("...ji,...jk->...ik", start, end)
    trace = r[..., 0, 0] + r[..., 1, 1] + r[..., 2, 2]
    angle: FloatArray = rotation_angle_of_parts(
        r[..., 2, 1] - r[..., 1, 2], r[..., 0, 2] - r[..., 2, 0], r[..., 1, 0] - r[..., 0, 1], trace
    )
    return angle


def validated_quaternion(quaternion: FloatArray, what: str = "quaternion") -> FloatArray:
    """Check ``quaternion`` (..., 4) is finite with unit norm (within tolerance) and normalise it."""
    q = np.asarray(quaternion, dtype=float)
    if q.shape[-1:] != (4,):
        raise InvalidInputError(f"{what} must have 4 components [w, x, y, z], got shape {q.shape}")
    if not np.all(np.isfinite(q)):
        raise InvalidInputError(f"{what} contains a non-finite number (NaN or Infinity)")
    norm = np.linalg.norm(q, axis=-1)
    worst = float(np.max(np.abs(norm - 1.0))) if norm.size else 0.0
    if worst > ORTHONORMAL_TOLERANCE:
        raise InvalidInputError(
            f"{what} is not a unit quaternion: | |q| - 1 | = {worst:.3g} (tolerance {ORTHONORMAL_TOLERANCE:g})"
        )
    return np.asarray(q / norm[..., None])
