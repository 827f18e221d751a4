"""Hand poses from user input: 4x4 matrices or position + quaternion, validated."""

from __future__ import annotations

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotation_kernel import (
    POSE_LAST_ROW,
    POSE_NOT_FINITE,
    POSE_NOT_ORTHONORMAL,
    POSE_OK,
    POSE_TOO_FAR,
    check_poses,
)
from swivel.kinematics.rotations import (
    ORTHONORMAL_TOLERANCE,
    FloatArray,
    quaternion_to_matrix,
    validated_quaternion,
)

#: Largest position component of a pose or frame offset [m]: about the Earth's radius, so site and map frames
#: (UTM) fit, and squares stay finite.
MAX_POSITION = 1e7


def _position_too_far(name: str, position: FloatArray) -> InvalidInputError:
    return InvalidInputError(f"{name} position {position.tolist()} m is beyond {MAX_POSITION:g} m in a component")


def _checked_matrices(array: FloatArray, what: str, indexed: bool) -> FloatArray:
    """Validated copies of the transforms (N, 4, 4); the first invalid one raises, named by index if
    ``indexed`` (``poses[17] rotation ...``)."""
    flat = np.ascontiguousarray(array, dtype=float)
    out = np.empty_like(flat)
    codes, deviation = np.empty(flat.shape[0], dtype=np.int64), np.empty(flat.shape[0])
    check_poses(flat, ORTHONORMAL_TOLERANCE, MAX_POSITION, out, codes, deviation)
    bad = np.flatnonzero(codes != POSE_OK)
    if bad.size:
        k = int(bad[0])
        name = f"{what}[{k}]" if indexed else what
        code = codes[k]
        if code == POSE_NOT_FINITE:
            raise InvalidInputError(f"{name} matrix contains a non-finite number (NaN or Infinity)")
        if code == POSE_LAST_ROW:
            raise InvalidInputError(f"{name} matrix last row must be [0, 0, 0, 1], got {flat[k, 3].tolist()}")
        if code == POSE_TOO_FAR:
            raise _position_too_far(name, flat[k, :3, 3])
        if code == POSE_NOT_ORTHONORMAL:
            raise InvalidInputError(
                f"{name} rotation is not orthonormal: max |R^T R - I| = {deviation[k]:.3g} "
                f"(tolerance {ORTHONORMAL_TOLERANCE:g})"
            )
        raise InvalidInputError(f"{name} rotation is a reflection (determinant -1), not a rotation")
    return out


def pose_from_matrix(matrix: object, what: str = "pose") -> FloatArray:
    """A validated ``transform_hand_to_world`` (4, 4) from a 4x4 homogeneous matrix [m] (or a batch (..., 4, 4)).

    The rotation block is projected onto the nearest exact rotation (after the orthonormality check).

    Raises:
        InvalidInputError: wrong shape, non-finite entries, bad last row, or a non-rotation block.
    """
    array = np.asarray(matrix, dtype=float)
    if array.shape[-2:] != (4, 4):
        raise InvalidInputError(f"{what} matrix must be 4x4, got shape {array.shape}")
    return _checked_matrices(array.reshape(-1, 4, 4), what, indexed=False).reshape(array.shape)


def pose_from_position_quaternion(position: object, quaternion: object, what: str = "pose") -> FloatArray:
    """A validated (4, 4) pose from ``position`` [m] (3,) and a unit quaternion ``[w, x, y, z]``."""
    p = np.asarray(position, dtype=float)
    if p.shape != (3,):
        raise InvalidInputError(f"{what} position must have 3 components, got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise InvalidInputError(f"{what} position contains a non-finite number (NaN or Infinity)")
    if np.abs(p).max() > MAX_POSITION:
        raise _position_too_far(what, p)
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
    return _checked_matrices(array, what, indexed=True)


def poses_from_positions_quaternions(positions: object, quaternions: object, what: str = "poses") -> FloatArray:
    """Validated poses (N, 4, 4) from positions (N, 3) [m] and unit quaternions (N, 4) [w, x, y, z]."""
    p, q = np.asarray(positions, dtype=float), np.asarray(quaternions, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3 or q.shape != (p.shape[0], 4):
        raise InvalidInputError(f"{what}: positions must be (N, 3) and quaternions (N, 4), got {p.shape}, {q.shape}")
    try:
        if not (np.all(np.isfinite(p)) and np.all(np.abs(p) <= MAX_POSITION)):
            raise InvalidInputError("non-finite or too distant position")
        out = np.tile(np.eye(4), (p.shape[0], 1, 1))
        out[:, :3, :3] = quaternion_to_matrix(validated_quaternion(q))
        out[:, :3, 3] = p
        return out
    except InvalidInputError:
        for index in range(p.shape[0]):
            pose_from_position_quaternion(p[index], q[index], f"{what}[{index}]")
        raise
