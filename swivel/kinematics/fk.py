"""Forward kinematics, vectorised over batches of configurations."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError, InvalidModelError
from swivel.kinematics.chain import Chain, as_chain
from swivel.kinematics.kernels import forward_kinematics_batch
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.kinematics.swivel_angle import swivel_angle


@dataclass(frozen=True)
class FKResult:
    """Forward kinematics of N configurations (all in the model's world frame).

    Attributes:
        pose: ``transform_hand_to_world``, shape (N, 4, 4) [m].
        shoulder, elbow, wrist, hand: Point positions, shape (N, 3) [m].
        phi: Swivel angle [rad] in (-pi, pi], shape (N,); 0 where undefined.
        phi_defined: False where the elbow lies on the shoulder-wrist line (straight arm).
        phi_fallback: True where the shoulder-wrist line is parallel to ``up`` (fallback reference used).
    """

    pose: FloatArray
    shoulder: FloatArray
    elbow: FloatArray
    wrist: FloatArray
    hand: FloatArray
    phi: FloatArray
    phi_defined: np.ndarray
    phi_fallback: np.ndarray


def as_configurations(q: object, dof: int) -> FloatArray:
    """Validate joint values: shape (dof,) or (N, dof), finite. Returns (N, dof)."""
    array = np.asarray(q, dtype=float)
    if array.ndim == 1:
        array = array[None, :]
    if array.ndim != 2 or array.shape[1] != dof:
        raise InvalidInputError(f"q must have shape ({dof},) or (N, {dof}), got {np.shape(q)}")  # type: ignore[call-overload]
    if not np.all(np.isfinite(array)):
        raise InvalidInputError("q contains a non-finite number (NaN or Infinity)")
    return array


#: Joint frames the reported points live in (0-based): J2 (shoulder), J4 (elbow), J6 (wrist).
_POINT_FRAMES = np.array([1, 3, 5], dtype=np.int64)


def _transform_points(frame: FloatArray, local: FloatArray) -> FloatArray:
    return np.asarray(frame[:, :3, :3] @ local + frame[:, :3, 3])


def _run(model: ArmModel | Chain, q: FloatArray, frame_rows: np.ndarray) -> tuple[FloatArray, FloatArray]:
    """Hand poses and the z-form joint frames ``frame_rows`` (coupled joints follow their couplings)."""
    chain = as_chain(model)
    poses = np.empty((q.shape[0], 4, 4))
    frames = np.empty((q.shape[0], frame_rows.shape[0], 4, 4))
    q = np.ascontiguousarray(chain.driven(q))
    forward_kinematics_batch(q, np.ascontiguousarray(chain.z_form), chain.offsets, frame_rows, poses, frames)
    return poses, frames


def forward_kinematics(model: ArmModel | Chain, q: object) -> FKResult:
    """Hand pose, arm points and swivel angle for joint values ``q`` [rad], shape (7,) or (N, 7), of a DH model or
    any 7-joint chain."""
    chain = as_chain(model)
    points = chain.points
    if points is None:
        raise InvalidModelError(f"arm points and the swivel angle need a 7-joint chain, this one has {chain.dof}")
    configurations = as_configurations(q, chain.dof)
    pose, frames = _run(chain, configurations, _POINT_FRAMES)
    shoulder = _transform_points(frames[:, 0], points.shoulder_in_j2)
    elbow = _transform_points(frames[:, 1], points.elbow_in_j4)
    wrist = _transform_points(frames[:, 2], points.wrist_in_j6)
    phi, defined, fallback = swivel_angle(shoulder, elbow, wrist, chain.up, points.fallback)
    return FKResult(
        pose=pose,
        shoulder=shoulder,
        elbow=elbow,
        wrist=wrist,
        hand=pose[:, :3, 3].copy(),
        phi=phi,
        phi_defined=defined,
        phi_fallback=fallback,
    )


def joint_frames(model: ArmModel | Chain, q: object) -> FloatArray:
    """Every joint frame ``transform_joint_i_to_world`` (z: joint i's axis) for joint values ``q`` [rad], shape (n,)
    or (N, n). Returns shape (N, n, 4, 4) [m]."""
    chain = as_chain(model)
    return _run(chain, as_configurations(q, chain.dof), np.arange(chain.dof, dtype=np.int64))[1]
