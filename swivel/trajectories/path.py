"""Cartesian hand paths: poses joined by straight lines with slerped orientation, parameterised by length.

The path parameter s [m] grows by sqrt(|dp|^2 + (ROTATION_LENGTH * dtheta)^2) along each piece, so that a
pure re-orientation of the hand still has a length and a speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray, matrix_to_quaternion, quaternion_to_matrix, rotation_angle

ROTATION_LENGTH = 0.1  # [m/rad] how much path length one radian of hand rotation counts for


@dataclass(frozen=True)
class PosePath:
    """A piecewise geodesic path through hand poses.

    Attributes:
        poses: ``transform_hand_to_world`` of the given poses, (M, 4, 4).
        knots: Path parameter of each given pose [m], (M,), starting at 0.
    """

    poses: FloatArray
    knots: FloatArray

    @property
    def length(self) -> float:
        return float(self.knots[-1])

    def at(self, s: FloatArray) -> FloatArray:
        """Poses (K, 4, 4) at path parameters ``s`` [m] (clipped to the path)."""
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.length)
        piece = np.clip(np.searchsorted(self.knots, s, side="right") - 1, 0, len(self.knots) - 2)
        span = self.knots[piece + 1] - self.knots[piece]
        u = np.where(span > 0, (s - self.knots[piece]) / np.where(span > 0, span, 1.0), 0.0)
        start, end = self.poses[piece], self.poses[piece + 1]
        out = np.zeros((s.size, 4, 4))
        out[:, 3, 3] = 1.0
        out[:, :3, 3] = (1 - u)[:, None] * start[:, :3, 3] + u[:, None] * end[:, :3, 3]
        out[:, :3, :3] = _slerp(start[:, :3, :3], end[:, :3, :3], u)
        return out

    def pose_fraction(self, s: float) -> float:
        """Where ``s`` lies as a fraction of the path length (0 at the start, 1 at the end)."""
        return float(s / self.length) if self.length > 0 else 0.0


def _slerp(start: FloatArray, end: FloatArray, u: FloatArray) -> FloatArray:
    """Rotations a fraction u of the way along the shortest rotation from ``start`` to ``end``."""
    q0, q1 = matrix_to_quaternion(start), matrix_to_quaternion(end)
    dot = np.sum(q0 * q1, axis=-1)
    q1 = np.where(dot[:, None] < 0, -q1, q1)
    dot = np.clip(np.abs(dot), -1.0, 1.0)
    angle = np.arccos(dot)
    small = angle < 1e-9
    sin = np.where(small, 1.0, np.sin(angle))
    w0 = np.where(small, 1 - u, np.sin((1 - u) * angle) / sin)
    w1 = np.where(small, u, np.sin(u * angle) / sin)
    q = w0[:, None] * q0 + w1[:, None] * q1
    return quaternion_to_matrix(q / np.linalg.norm(q, axis=-1, keepdims=True))


def pose_path(poses: FloatArray) -> PosePath:
    """The path through ``poses`` (M, 4, 4), M >= 2; consecutive duplicates are rejected."""
    if poses.ndim != 3 or poses.shape[0] < 2 or poses.shape[1:] != (4, 4):
        raise InvalidInputError(f"a path needs at least 2 poses of shape (4, 4), got shape {poses.shape}")
    translation = np.linalg.norm(np.diff(poses[:, :3, 3], axis=0), axis=1)
    rotation = rotation_angle(poses[:-1, :3, :3], poses[1:, :3, :3])
    pieces = np.hypot(translation, ROTATION_LENGTH * rotation)
    if np.any(pieces <= 1e-12):
        index = int(np.argmax(pieces <= 1e-12))
        raise InvalidInputError(f"poses {index} and {index + 1} are the same: a path piece must have a length")
    return PosePath(poses=poses, knots=np.concatenate([[0.0], np.cumsum(pieces)]))
