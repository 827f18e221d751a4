"""Hand poses in anatomical terms: a position and two unit vectors, the palm's outward normal and the fingers.

The human models' hand frame (``docs/human-arm.md``): z toward the fingertips (wrist to fingertips), x out of
the palm, y = z x x (right-handed: toward the little finger on the left hand, toward the thumb on the right).
"""

from __future__ import annotations

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.pose import pose_from_matrix
from swivel.kinematics.rotations import FloatArray

#: How far from unit length, and from orthogonal (|palm_normal . fingers|), the two directions may be.
UNIT_TOLERANCE = 1e-3
ORTHOGONAL_TOLERANCE = 1e-3


def _direction(value: object, name: str) -> FloatArray:
    vector = np.asarray(value, dtype=float)
    if vector.shape != (3,) or not np.all(np.isfinite(vector)):
        raise InvalidInputError(f"{name} must be 3 finite numbers, got {np.asarray(value).tolist()}")
    length = float(np.linalg.norm(vector))
    if abs(length - 1.0) > UNIT_TOLERANCE:
        raise InvalidInputError(
            f"{name} must be a unit vector (length within {UNIT_TOLERANCE:g} of 1), got length {length:.6g}"
        )
    return vector / length


def pose_from_hand_vectors(position: object, palm_normal: object, fingers: object) -> FloatArray:
    """``transform_hand_to_world`` (4x4) from the hand position [m] and two unit directions in the base frame.

    Args:
        position: Hand (grip) point [m].
        palm_normal: Outward normal of the palm (the hand frame's x).
        fingers: Wrist-to-fingertips direction (the hand frame's z).

    Raises:
        InvalidInputError: a direction is not of unit length, or the two are not orthogonal (each within 1e-3).
    """
    x = _direction(palm_normal, "palm_normal")
    z = _direction(fingers, "fingers")
    dot = float(x @ z)
    if abs(dot) > ORTHOGONAL_TOLERANCE:
        angle = float(np.degrees(np.arccos(np.clip(dot, -1.0, 1.0))))
        raise InvalidInputError(
            f"palm_normal and fingers must be orthogonal (|dot| within {ORTHOGONAL_TOLERANCE:g}), got dot = "
            f"{dot:.6g} ({angle:.4g} deg apart)"
        )
    z = z - dot * x  # the nearest orthonormal pair (exact when they already are)
    z /= np.linalg.norm(z)
    p = np.asarray(position, dtype=float)
    if p.shape != (3,):
        raise InvalidInputError(f"position must be 3 numbers [m], got shape {p.shape}")
    matrix = np.eye(4)
    matrix[:3, 0], matrix[:3, 1], matrix[:3, 2] = x, np.cross(z, x), z
    matrix[:3, 3] = p
    return pose_from_matrix(matrix)
