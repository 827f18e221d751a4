"""Anatomical angles of an arm posture: ISB (Wu et al. 2005) and MoBL-ARMS (Saul et al. 2015) coordinates.

The angles are read from the posture's geometry, never from the model's joint values, so they mean the same
whatever a chain's zero positions, axis signs or side: the FK points shoulder S, elbow E, wrist W and the hand
frame (hand z = wrist -> fingertips, the "fingers"; hand x = the outward normal of the palm), all in the model's
base frame, which for a human arm is thorax-aligned with **X forward, Y left, Z up** (origin at the shoulder).

Conventions (the one place they are written down; tests in ``tests/test_anatomy_angles.py``):

* **Side.** A left arm is mirrored (y -> -y) onto a right arm first, and ISB's right-side frames are used, so an
  angle means the same anatomical motion on both sides (a left and a right posture that are mirror images
  give equal angles).
* **Thorax frame** (ISB, right side): X_t forward = +X, Y_t up = +Z, Z_t right = -Y of the base frame.
* **Humerus frame** (ISB option 2): Y_h from E to S (up the shaft); Z_h along Y_h x Y_f, with Y_f from W to E,
  which is the elbow's flexion axis (lateral); X_h = Y_h x Z_h (forward). For a straight elbow, where the points
  leave Z_h undefined, the chain's elbow axis (joint 4) is used, signed as it is at a flexed elbow.
* **Thoracohumeral angles**, Y-X-Y sequence of the humerus in the thorax, ``Ry(a) Rx(b) Ry(c)``:
  ``plane_of_elevation`` = a (0 = the frontal plane, abduction; +90 deg = forward flexion in the sagittal plane),
  ``elevation`` = -b in [0, pi] (0 = hanging, 90 deg = horizontal, 180 deg = overhead), ``axial_rotation`` = c
  (internal rotation positive). Hanging or overhead is a gimbal: the plane is reported as 0 and the axial
  rotation carries the whole rotation about the vertical (flag ``shoulder``).
* **Elbow flexion**: the angle from Y_h to Y_f about Z_h, in [0, pi] (0 = fully extended; a hyperextended elbow
  reads as flexion of a humerus turned half a turn). The carrying angle is zero in these chains.
* **Forearm and wrist**, from the hand relative to the forearm frame ``F = R_h Rz(elbow_flexion)``, with the
  ISB third-metacarpal frame of the hand: Y_m = -fingers (proximal), X_m = palm normal, Z_m = X_m x Y_m.
  ISB order ``Ry(p) Rz(flexion) Rx(deviation)``: ``pronation`` = p - 90 deg, i.e. **0 at neutral** (thumb up
  with the elbow at 90 deg), pronation (palm turning down) positive, supination negative (ISB's own zero is
  full supination: add 90 deg); ``wrist_flexion`` toward the palm positive, extension negative, in
  [-90, 90] deg; ``wrist_deviation`` ulnar positive, radial negative. Wrist flexion of +-90 deg is a gimbal
  (flag ``wrist``): the deviation is reported as 0.
* **MoBL-ARMS coordinates** on MoBL's nominal axes: ``elv_angle`` = plane_of_elevation, ``shoulder_elv`` =
  elevation, ``shoulder_rot`` = axial_rotation + plane_of_elevation (MoBL undoes the plane before the axial
  rotation), ``elbow_flexion`` = elbow_flexion, and the forearm and wrist in MoBL's order
  ``Ry(pro_sup + 90 deg) Rx(deviation) Rz(flexion)``: ``pro_sup`` 0 at neutral, pronation positive (measured on
  the MoBL-ARMS model in OpenSim), ``deviation`` ulnar positive, ``flexion`` palmar positive. Both sets describe
  the same posture exactly; :func:`isb_to_mobl` and :func:`mobl_to_isb` convert between them.

All angles are in radians, wrapped to (-pi, pi].
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np

from swivel.anatomy.euler import compose, decompose_yxy, decompose_yxz, decompose_yzx, rotations
from swivel.errors import InvalidInputError
from swivel.kinematics.fk import _run, as_configurations, forward_kinematics
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.angles import wrap_to_pi

Side = Literal["left", "right"]

ISB_NAMES = (
    "plane_of_elevation",
    "elevation",
    "axial_rotation",
    "elbow_flexion",
    "pronation",
    "wrist_flexion",
    "wrist_deviation",
)
MOBL_NAMES = ("elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion", "pro_sup", "deviation", "flexion")

#: Columns of the thorax frame (ISB, right side) in the base frame: X_t = +X, Y_t = +Z, Z_t = -Y.
THORAX_IN_BASE = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
#: The mirror y -> -y that maps a left arm onto a right arm.
MIRROR = np.diag([1.0, -1.0, 1.0])
#: Shortest upper arm or forearm [m] for which the segment frames are defined.
MIN_SEGMENT = 1e-6
#: |Y_h x Y_f| below this counts as a straight elbow (the points leave the humerus's rotation undefined).
STRAIGHT_ELBOW = 1e-9
_QUARTER = np.pi / 2


@dataclass(frozen=True)
class AnatomicalAngles:
    """Anatomical angles of N postures [rad].

    Attributes:
        side: ``left`` or ``right``.
        isb: (N, 7) in :data:`ISB_NAMES` order.
        mobl_arms: (N, 7) in :data:`MOBL_NAMES` order.
        shoulder_gimbal: (N,) elevation 0 or 180 deg: the plane of elevation is set to 0.
        elbow_straight: (N,) the elbow axis came from the chain, not from the points.
        wrist_gimbal: (N,) wrist flexion +-90 deg: the deviation is set to 0.
    """

    side: Side
    isb: FloatArray
    mobl_arms: FloatArray
    shoulder_gimbal: np.ndarray
    elbow_straight: np.ndarray
    wrist_gimbal: np.ndarray


def model_side(model: ArmModel, side: str | None = None) -> Side:
    """The arm's side: ``side`` if given, else from a built-in human arm's id (``human-arm-left``/``-right``)."""
    chosen = (
        side
        or getattr(model, "side", None)
        or {"human-arm-left": "left", "human-arm-right": "right"}.get(model.id or "")
    )
    if chosen not in ("left", "right"):
        raise InvalidInputError(
            f"anatomical angles need the arm's side: model {model.id or model.name!r} is not a built-in human arm, "
            f'so give "side": "left" or "right" (got {chosen!r})'
        )
    return chosen  # type: ignore[return-value]


def _unit(v: FloatArray) -> FloatArray:
    return np.asarray(v / np.linalg.norm(v, axis=-1, keepdims=True))


def _to_thorax(vectors: FloatArray, side: Side) -> FloatArray:
    """Base-frame vectors (N, 3) in the right-side thorax frame (a left arm mirrored first)."""
    mirrored = vectors @ MIRROR if side == "left" else vectors
    return np.asarray(mirrored @ THORAX_IN_BASE)


def angles_from_geometry(
    shoulder: FloatArray,
    elbow: FloatArray,
    wrist: FloatArray,
    hand_rotation: FloatArray,
    side: Side,
    elbow_axis: FloatArray | None = None,
) -> AnatomicalAngles:
    """ISB and MoBL-ARMS angles of N postures given by their points and hand frames (module docstring).

    Args:
        shoulder, elbow, wrist: (N, 3) points in the base frame [m].
        hand_rotation: (N, 3, 3) hand frame in the base frame (columns x = palm normal, y, z = fingers).
        side: ``left`` or ``right``.
        elbow_axis: (N, 3) the elbow's flexion axis (any sign convention of a flexed elbow's Y_h x Y_f), used
            where the elbow is straight; without it a straight elbow takes the axis normal to the upper arm
            and the palm normal.

    Returns:
        The angles [rad] and the degenerate-case flags.
    """
    upper_arm, forearm = _to_thorax(shoulder - elbow, side), _to_thorax(elbow - wrist, side)
    shortest = min(np.linalg.norm(upper_arm, axis=-1).min(), np.linalg.norm(forearm, axis=-1).min(), np.inf)
    if not shortest > MIN_SEGMENT:
        raise InvalidInputError(
            f"anatomical angles need an upper arm and a forearm: a shoulder-elbow or elbow-wrist distance is "
            f"{shortest:.3g} m (at most {MIN_SEGMENT:g} m)"
        )
    y_h, y_f = _unit(upper_arm), _unit(forearm)
    palm = _to_thorax(hand_rotation[..., :, 0], side)
    fingers = _to_thorax(hand_rotation[..., :, 2], side)
    normal = np.cross(y_h, y_f)
    straight = np.linalg.norm(normal, axis=-1) < STRAIGHT_ELBOW
    if np.any(straight):
        fallback = np.cross(y_h, palm) if elbow_axis is None else _to_thorax(elbow_axis, side)
        if elbow_axis is not None and side == "left":
            fallback = -fallback  # a mirror turns axial vectors (cross products) the other way
        fallback = fallback - np.sum(fallback * y_h, axis=-1, keepdims=True) * y_h
        normal = np.where(straight[:, None], fallback, normal)
    z_h = _unit(normal)
    humerus = np.stack([np.cross(y_h, z_h), y_h, z_h], axis=-1)
    shoulder_angles, shoulder_gimbal = decompose_yxy(humerus)
    flexion = np.arctan2(np.sum(np.cross(y_h, y_f) * z_h, axis=-1), np.sum(y_h * y_f, axis=-1))
    y_m = -_unit(fingers)
    x_m = _unit(palm - np.sum(palm * y_m, axis=-1, keepdims=True) * y_m)
    hand = np.stack([x_m, y_m, np.cross(x_m, y_m)], axis=-1)
    forearm = humerus @ rotations("z", flexion)
    relative = np.swapaxes(forearm, -1, -2) @ hand
    isb_distal, wrist_gimbal = decompose_yzx(relative)
    mobl_distal, _ = decompose_yxz(relative)
    plane, beta, axial = shoulder_angles.T
    isb = np.stack([plane, -beta, axial, flexion, isb_distal[:, 0] - _QUARTER, *isb_distal[:, 1:].T], axis=-1)
    mobl = np.stack(
        [plane, -beta, axial + plane, flexion, mobl_distal[:, 0] - _QUARTER, *mobl_distal[:, 1:].T], axis=-1
    )
    return AnatomicalAngles(
        side=side,
        isb=wrap_to_pi(isb),
        mobl_arms=wrap_to_pi(mobl),
        shoulder_gimbal=shoulder_gimbal,
        elbow_straight=straight,
        wrist_gimbal=wrist_gimbal,
    )


#: Joint frame rows (0-based) of the elbow axis (J4) for the straight-elbow fallback.
_ELBOW_FRAME = np.array([3], dtype=np.int64)


@lru_cache(maxsize=256)  # per model object (models hash by identity)
def _elbow_axis_sign(model: ArmModel) -> float:
    """+1 or -1: the sign linking the chain's joint-4 axis to Y_h x Y_f at a flexed elbow."""
    lower = np.where(np.isfinite(model.lower), model.lower, -np.pi)
    upper = np.where(np.isfinite(model.upper), model.upper, np.pi)
    for fraction in (0.5, 0.25, 0.75, 0.1, 0.9):
        q = (lower + fraction * (upper - lower))[None]
        fk = forward_kinematics(model, q)
        normal = np.cross(fk.shoulder - fk.elbow, fk.elbow - fk.wrist)[0]
        if np.linalg.norm(normal) > 1e-6:
            _, frames = _run(model, q, _ELBOW_FRAME)
            return 1.0 if float(frames[0, 0, :3, 2] @ normal) >= 0 else -1.0
    return 1.0


def anatomical_angles(model: ArmModel, q: object, side: str | None = None) -> AnatomicalAngles:
    """ISB and MoBL-ARMS angles [rad] of configurations ``q`` [rad], shape (7,) or (N, 7), from their FK.

    ``side`` is needed for models other than the built-in human arms (see :func:`model_side`).
    """
    arm_side = model_side(model, side)
    configurations = as_configurations(q, model.dof)
    fk = forward_kinematics(model, configurations)
    _, frames = _run(model, configurations, _ELBOW_FRAME)
    axis = _elbow_axis_sign(model) * frames[:, 0, :3, 2]
    return angles_from_geometry(fk.shoulder, fk.elbow, fk.wrist, fk.pose[:, :3, :3], arm_side, axis)


def mobl_to_isb(mobl: FloatArray) -> FloatArray:
    """ISB angles (N, 7) [rad] of MoBL-ARMS coordinates (N, 7) [rad] (exact on MoBL's nominal axes)."""
    mobl = np.atleast_2d(np.asarray(mobl, dtype=float))
    distal, _ = decompose_yzx(compose("yxz", mobl[:, 4:] + [_QUARTER, 0.0, 0.0]))
    shoulder = np.stack([mobl[:, 0], mobl[:, 1], mobl[:, 2] - mobl[:, 0], mobl[:, 3]], axis=-1)
    return wrap_to_pi(np.concatenate([shoulder, distal - [_QUARTER, 0.0, 0.0]], axis=-1))


def isb_to_mobl(isb: FloatArray) -> FloatArray:
    """MoBL-ARMS coordinates (N, 7) [rad] of ISB angles (N, 7) [rad] (exact on MoBL's nominal axes)."""
    isb = np.atleast_2d(np.asarray(isb, dtype=float))
    distal, _ = decompose_yxz(compose("yzx", isb[:, 4:] + [_QUARTER, 0.0, 0.0]))
    shoulder = np.stack([isb[:, 0], isb[:, 1], isb[:, 2] + isb[:, 0], isb[:, 3]], axis=-1)
    return wrap_to_pi(np.concatenate([shoulder, distal - [_QUARTER, 0.0, 0.0]], axis=-1))


def posture_frames(isb: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Humerus, forearm and hand (third metacarpal) frames (N, 3, 3) in the right-side thorax frame."""
    isb = np.atleast_2d(np.asarray(isb, dtype=float))
    humerus = compose("yxy", np.stack([isb[:, 0], -isb[:, 1], isb[:, 2]], axis=-1))
    forearm = humerus @ rotations("z", isb[:, 3])
    hand = forearm @ compose("yzx", isb[:, 4:] + [_QUARTER, 0.0, 0.0])
    return humerus, forearm, hand
