"""From anatomical angles back to joint values: the posture the angles describe, solved by closed-form IK.

The angles fix the humerus, forearm and hand frames in the thorax (``swivel.anatomy.angles``); the model's own
segment lengths place the elbow, wrist and hand on them; the closed-form IK at the swivel angle of that elbow
returns eight branches, and the one whose FK is closest to the posture wins (inside the limits when one is as
close). For an arm model the answer is exact (residuals at round-off); a chain whose geometry cannot take the
posture gets the closest branch and says by how much it misses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.anatomy.angles import MIRROR, THORAX_IN_BASE, Side, model_side, posture_frames
from swivel.errors import InvalidInputError
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray, rotation_angle
from swivel.kinematics.swivel_angle import swivel_angle
from swivel.solvers.closed_form import require_srs, solve_at_phi

#: Residuals within this [m or rad] of the best branch's count as equally close (then the limits decide).
TIE = 1e-9


@dataclass(frozen=True)
class InverseAngles:
    """Joint values realising anatomical angles, and how closely they do.

    Attributes:
        q: (N, 7) joint values [rad]: the closed-form branch closest to the posture, inside the limits if one is.
        position_residual: (N,) largest distance [m] of FK's elbow, wrist and hand points from the posture's.
        orientation_residual: (N,) angle [rad] between FK's hand frame and the posture's.
        within_limits: (N,) whether ``q`` is inside the model's joint limits.
    """

    q: FloatArray
    position_residual: FloatArray
    orientation_residual: FloatArray
    within_limits: np.ndarray


def _to_base(vectors: FloatArray, side: Side) -> FloatArray:
    """Right-side thorax-frame vectors (N, 3) in the base frame (mirrored back for a left arm)."""
    base = vectors @ THORAX_IN_BASE.T
    return np.asarray(base @ MIRROR if side == "left" else base)


def posture_of(model: ArmModel, isb: FloatArray, side: Side) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Elbow and wrist points (N, 3) [m] and hand poses (N, 4, 4) of ISB angles on ``model``'s segments."""
    srs = require_srs(model)
    humerus, forearm, hand = posture_frames(isb)
    elbow = srs.shoulder - srs.upper_arm * _to_base(humerus[:, :, 1], side)
    wrist = elbow - srs.forearm * _to_base(forearm[:, :, 1], side)
    palm = _to_base(hand[:, :, 0], side)
    fingers = -_to_base(hand[:, :, 1], side)
    rotation = np.stack([palm, np.cross(fingers, palm), fingers], axis=-1)
    reference = forward_kinematics(model, np.zeros(model.dof))
    hand_offset = reference.pose[0, :3, :3].T @ (reference.hand[0] - reference.wrist[0])
    poses = np.zeros((len(isb), 4, 4))
    poses[:, :3, :3] = rotation
    poses[:, :3, 3] = wrist + rotation @ hand_offset
    poses[:, 3, 3] = 1.0
    return elbow, wrist, poses


def configuration_from_angles(model: ArmModel, isb: object, side: str | None = None) -> InverseAngles:
    """Joint values [rad] whose posture has the ISB angles ``isb`` [rad], shape (7,) or (N, 7).

    Convert MoBL-ARMS coordinates first with :func:`swivel.anatomy.mobl_to_isb`.
    """
    arm_side = model_side(model, side)
    angles = np.atleast_2d(np.asarray(isb, dtype=float))
    if angles.ndim != 2 or angles.shape[1] != 7 or not np.all(np.isfinite(angles)):
        raise InvalidInputError(f"anatomical angles must be finite with shape (7,) or (N, 7), got {np.shape(isb)}")  # type: ignore[call-overload]
    elbow, wrist, poses = posture_of(model, angles, arm_side)
    shoulder = np.broadcast_to(model.srs.shoulder, elbow.shape)  # type: ignore[union-attr]
    phi, _, _ = swivel_angle(shoulder, elbow, wrist, model.up, model.points.fallback)
    solved = solve_at_phi(model, poses, phi)
    n, branches = solved.q.shape[:2]
    fk = forward_kinematics(model, solved.q.reshape(-1, model.dof))
    targets = {"elbow": elbow, "wrist": wrist, "hand": poses[:, :3, 3]}
    position = np.max(
        [
            np.linalg.norm(getattr(fk, name).reshape(n, branches, 3) - p[:, None], axis=-1)
            for name, p in targets.items()
        ],
        axis=0,
    )
    orientation = rotation_angle(fk.pose[:, :3, :3].reshape(n, branches, 3, 3), poses[:, None, :3, :3])
    score = position + orientation
    close = score <= score.min(axis=1, keepdims=True) + TIE
    choice = np.argmax(close & solved.within_limits, axis=1)
    choice = np.where(np.any(close & solved.within_limits, axis=1), choice, np.argmin(score, axis=1))
    rows = np.arange(n)
    return InverseAngles(
        q=solved.q[rows, choice],
        position_residual=position[rows, choice],
        orientation_residual=orientation[rows, choice],
        within_limits=solved.within_limits[rows, choice],
    )
