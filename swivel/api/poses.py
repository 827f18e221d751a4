"""Hand poses from requests: a matrix, a position and quaternion, or (human models) a position, the palm's
normal and the fingers' direction. Validated into 4x4 ``transform_hand_to_world``."""

from __future__ import annotations

import numpy as np

from swivel.api import schemas
from swivel.errors import InvalidInputError
from swivel.kinematics.anatomical_pose import pose_from_hand_vectors
from swivel.kinematics.model import ArmModel
from swivel.kinematics.pose import (
    pose_from_matrix,
    pose_from_position_quaternion,
    poses_from_matrices,
    poses_from_positions_quaternions,
)
from swivel.kinematics.rotations import FloatArray
from swivel.models import HUMAN_MODEL_IDS

AnyPose = schemas.MatrixPose | schemas.PositionQuaternionPose | schemas.AnatomicalPose


def _anatomical(pose: schemas.AnatomicalPose, model: ArmModel | None, what: str = "pose") -> FloatArray:
    if model is not None and model.id not in HUMAN_MODEL_IDS:
        raise InvalidInputError(
            f"{what}: palm_normal and fingers describe a human hand; model {model.id or model.name!r} is not a "
            "human arm (give a matrix or a position and quaternion)"
        )
    try:
        return pose_from_hand_vectors(pose.position, pose.palm_normal, pose.fingers)
    except InvalidInputError as exc:
        raise InvalidInputError(f"{what}: {exc}") from exc


def parse_pose(pose: AnyPose, model: ArmModel | None = None) -> FloatArray:
    """A validated 4x4 pose; an anatomical pose needs a human ``model``."""
    if isinstance(pose, schemas.MatrixPose):
        return pose_from_matrix(pose.matrix)
    if isinstance(pose, schemas.AnatomicalPose):
        return _anatomical(pose, model)
    return pose_from_position_quaternion(pose.position, pose.quaternion)


def parse_poses(poses: list[AnyPose], model: ArmModel | None = None) -> FloatArray:
    """Validated (N, 4, 4) poses, vectorised per kind; an invalid pose is named by its index."""
    out = np.empty((len(poses), 4, 4))
    for i, p in enumerate(poses):
        if isinstance(p, schemas.AnatomicalPose):
            out[i] = _anatomical(p, model, f"poses[{i}]")
    matrices = [(i, p) for i, p in enumerate(poses) if isinstance(p, schemas.MatrixPose)]
    others = [(i, p) for i, p in enumerate(poses) if isinstance(p, schemas.PositionQuaternionPose)]
    if matrices:
        out[[i for i, _ in matrices]] = poses_from_matrices([p.matrix for _, p in matrices])
    if others:
        out[[i for i, _ in others]] = poses_from_positions_quaternions(
            [p.position for _, p in others], [p.quaternion for _, p in others]
        )
    return out
