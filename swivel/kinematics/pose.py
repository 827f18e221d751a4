"""Hand poses from user input: 4x4 matrices or position + quaternion, validated."""

from __future__ import annotations

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import (
    FloatArray,
    quaternion_to_matrix,
    validated_quaternion,
    validated_rotation,
)

_LAST_ROW = np.array([0.0, 0.0, 0.0, 1.0])


def pose_from_matrix(matrix: object, what: str = "pose") -> FloatArray:
    """A validated ``transform_hand_to_world`` (4, 4) from a 4x4 homogeneous matrix [m] (or a batch (..., 4, 4)).

    The rotation block is projected onto the nearest exact rotation (after the orthonormality check).

    Raises:
        InvalidInputError: wrong shape, non-finite entries, bad last row, or a non-rotation block.
    """
    array = np.asarray(matrix, dtype=float)
    if array.shape[-2:] != (4, 4):
        raise InvalidInputError(f"{what} matrix must be 4x4, got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise InvalidInputError(f"{what} matrix contains a non-finite number (NaN or Infinity)")
    if np.any(np.abs(array[..., 3, :] - _LAST_ROW) > 1e-9):
        raise InvalidInputError(f"{what} matrix last row must be [0, 0, 0, 1], got {array[..., 3, :].tolist()}")
    out = array.copy()
    out[..., :3, :3] = validated_rotation(array[..., :3, :3], f"{what} rotation")
    return out


def pose_from_position_quaternion(position: object, quaternion: object, what: str = "pose") -> FloatArray:
    """A validated (4, 4) pose from ``position`` [m] (3,) and a unit quaternion ``[w, x, y, z]``."""
    p = np.asarray(position, dtype=float)
    if p.shape != (3,):
        raise InvalidInputError(f"{what} position must have 3 components, got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise InvalidInputError(f"{what} position contains a non-finite number (NaN or Infinity)")
    q = validated_quaternion(np.asarray(quaternion, dtype=float), f"{what} quaternion")
    out = np.eye(4)
    out[:3, :3] = quaternion_to_matrix(q)
    out[:3, 3] = p
    return out


def poses_from_matrices(matrices: object, what: str = "poses") -> FloatArray:
    """Validated poses (N, 4, 4); an invalid one is reported by its index (``poses[17] rotation ...``)."""
    array = np.asarray(matrices, dtype=float)
    if array.ndim != 3 or array.shape[1:] != (4, 4):
        raise InvalidInputError(f"{what} must have shape (N, 4, 4), got {array.shape}")
    try:
        return pose_from_matrix(array, what)
    except InvalidInputError:
        for index in range(array.shape[0]):
            pose_from_matrix(array[index], f"{what}[{index}]")
        raise


def poses_from_positions_quaternions(positions: object, quaternions: object, what: str = "poses") -> FloatArray:
    """Validated poses (N, 4, 4) from positions (N, 3) [m] and unit quaternions (N, 4) [w, x, y, z]."""
    p, q = np.asarray(positions, dtype=float), np.asarray(quaternions, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3 or q.shape != (p.shape[0], 4):
        raise InvalidInputError(f"{what}: positions must be (N, 3) and quaternions (N, 4), got {p.shape}, {q.shape}")
    try:
        if not np.all(np.isfinite(p)):
            raise InvalidInputError("non-finite position")
        out = np.tile(np.eye(4), (p.shape[0], 1, 1))
        out[:, :3, :3] = quaternion_to_matrix(validated_quaternion(q))
        out[:, :3, 3] = p
        return out
    except InvalidInputError:
        for index in range(p.shape[0]):
            pose_from_position_quaternion(p[index], q[index], f"{what}[{index}]")
        raise
