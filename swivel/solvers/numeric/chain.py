"""Pose errors of the numeric solvers, and the chain they work on (re-exported from ``swivel.kinematics.chain``,
the one chain representation and its forward kinematics)."""

from __future__ import annotations

from typing import Literal

import numpy as np
from scipy.spatial.transform import Rotation

from swivel.kinematics.chain import (
    DEFAULT_VELOCITY,
    MAX_JOINTS,
    MIN_JOINTS,
    Chain,
    axis_rotation,
    axis_rotations,
    chain_forward,
    chain_forward_batch,
    validated_q,
)
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray, rotation_angle

__all__ = [
    "DEFAULT_VELOCITY",
    "MAX_JOINTS",
    "MIN_JOINTS",
    "Chain",
    "axis_errors",
    "axis_rotation",
    "axis_rotations",
    "chain_forward",
    "chain_forward_batch",
    "chain_from_model",
    "pose_errors",
    "rotation_vector",
    "validated_q",
]


def pose_errors(transform_hand_to_world: FloatArray, target: FloatArray) -> tuple[float, float]:
    """Position error [m] and orientation error [rad] (angle of ``R^T R_target``) between two poses."""
    position = float(np.linalg.norm(transform_hand_to_world[:3, 3] - target[:3, 3]))
    return position, float(rotation_angle(transform_hand_to_world[:3, :3], target[:3, :3]))


def rotation_vector(rotation: FloatArray) -> FloatArray:
    """The rotation vector (axis times angle [rad], angle in [0, pi]) of a rotation matrix (3, 3): exact to
    round-off at every angle, including near 0 and pi (scipy's quaternion route)."""
    return np.asarray(Rotation.from_matrix(rotation).as_rotvec())


def axis_errors(
    transform_hand_to_world: FloatArray, target: FloatArray, frame: Literal["target", "world"]
) -> tuple[FloatArray, FloatArray]:
    """Per-axis pose errors of ``transform_hand_to_world`` (the FK) from ``target``, both (4, 4) [m].

    Args:
        transform_hand_to_world: The reached hand pose.
        target: The target hand pose.
        frame: ``target``: position error R*^T (p - p*) and the rotation vector of R*^T R, both in the target's
            hand frame; ``world``: p - p* and the rotation vector of R R*^T, both in the world frame.

    Returns:
        Position error (3,) [m] and orientation error (3,) [rad].
    """
    rotation, target_rotation = transform_hand_to_world[:3, :3], target[:3, :3]
    position = transform_hand_to_world[:3, 3] - target[:3, 3]
    if frame == "target":
        return target_rotation.T @ position, rotation_vector(target_rotation.T @ rotation)
    return position, rotation_vector(rotation @ target_rotation.T)


def chain_from_model(model: ArmModel) -> Chain:
    """The chain of a DH model: ``model.chain`` (one object per model: solver caches key on it)."""
    return model.chain
