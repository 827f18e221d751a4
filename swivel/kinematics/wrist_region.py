"""The wrist region's geometry and predicate (numpy): where the forearm's long axis points as seen from the hand.

The region (:class:`~swivel.kinematics.model.WristRegion`, why and how it is solved exactly: ``swivel.solvers.wrist``)
bounds ``v``, the forearm axis seen from the hand, in the region frame (z: v at neutral, x: the way flexion tilts
it, y: the way ulnar deviation tilts it): inside means ``(v_x / tan F)^2 + (v_y / tan D)^2 <= v_z^2`` with
v_z > 0 and F, D the quadrant's ranges. Its normalised margin is ``1 - s*``, s* the scale of the ranges whose
boundary passes through v, so a configuration is within ``tolerance`` of it when v is inside the region of the
ranges scaled by ``1 + tolerance``.
"""

from __future__ import annotations

import numpy as np

from swivel.errors import InvalidModelError
from swivel.kinematics.chain import Chain, as_chain
from swivel.kinematics.model import ArmModel, WristRegion
from swivel.kinematics.rotations import FloatArray
from swivel.kinematics.srs import SRSGeometry

#: The region frame must be orthonormal to this (joints 6 and 7 perpendicular to each other and to joint 5).
FRAME_TOLERANCE = 1e-9


def _srs(model: ArmModel | Chain) -> SRSGeometry:
    geometry = as_chain(model).srs
    if geometry is None:
        raise InvalidModelError(f"a wrist region needs an SRS model; {model.name!r} is not ({model.srs_problem})")
    return geometry


def _direction_in_j7(p1: FloatArray, p2: FloatArray, t6: float, t7: float) -> FloatArray:
    """The axis of joint 5 in the frame of joint 7: ``Rz(-t7) P2^T Rz(-t6) P1^T e_z``."""

    def rz_t(t: float) -> FloatArray:
        c, s = np.cos(t), np.sin(t)
        return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])

    return np.asarray(rz_t(t7) @ p2.T @ rz_t(t6) @ p1.T @ np.array([0.0, 0.0, 1.0]))


def region_frame(model: ArmModel | Chain) -> FloatArray:
    """Q (3, 3): the frame of joint 7 to the region frame (rows: the x, y, z axes in joint frame 7).

    Raises:
        InvalidModelError: joints 6 and 7 are not perpendicular to each other and to joint 5 at q6 = q7 = 0
            (then a pure flexion would not tilt the forearm axis by its own angle).
    """
    triple = _srs(model).wrist_triple
    o6, o7 = as_chain(model).offsets[5], as_chain(model).offsets[6]
    z = _direction_in_j7(triple.p1, triple.p2, o6, o7)
    x = _direction_in_j7(triple.p1, triple.p2, o6 + np.pi / 2, o7)  # tilted 90 deg by +q6
    y = _direction_in_j7(triple.p1, triple.p2, o6, o7 + np.pi / 2)  # tilted 90 deg by +q7
    frame = np.stack([x, y, z])
    if np.max(np.abs(frame @ frame.T - np.eye(3))) > FRAME_TOLERANCE:
        raise InvalidModelError(
            "a wrist region needs joints 6 and 7 perpendicular to each other and to joint 5 at q6 = q7 = 0 "
            "(an SRS wrist with +-90 deg twists and offsets that put the wrist straight at zero)"
        )
    return frame


def wrist_region_of(model: ArmModel | Chain) -> WristRegion:
    if model.wrist_region is None:
        raise InvalidModelError(f"model {model.name!r} has no wrist region")
    return model.wrist_region


def region_directions(model: ArmModel | Chain, q: FloatArray) -> FloatArray:
    """v, the forearm axis seen from the hand, in the region frame, for configurations q (..., 7): (..., 3)."""
    q = np.asarray(q, dtype=float)
    triple = _srs(model).wrist_triple
    t6, t7 = q[..., 5] + as_chain(model).offsets[5], q[..., 6] + as_chain(model).offsets[6]
    a = triple.p1.T[:, 2]
    c6, s6 = np.cos(t6), np.sin(t6)
    a6 = np.stack([c6 * a[0] + s6 * a[1], -s6 * a[0] + c6 * a[1], np.full_like(t6, a[2])], axis=-1)
    b = a6 @ triple.p2  # P2^T a, row vectors
    c7, s7 = np.cos(t7), np.sin(t7)
    w = np.stack([c7 * b[..., 0] + s7 * b[..., 1], -s7 * b[..., 0] + c7 * b[..., 1], b[..., 2]], axis=-1)
    return np.asarray(w @ region_frame(model).T)


def region_tilt(model: ArmModel | Chain, q: FloatArray) -> tuple[float, float]:
    """(tilt, boundary) [rad] of one configuration q (7,): the forearm axis's angle from neutral seen from the
    hand, and the region's boundary angle in the same direction (for messages: inside when tilt <= boundary)."""
    region = wrist_region_of(model)
    x, y, z = region_directions(model, q)
    rho = float(np.hypot(x, y))
    f = region.flexion_upper if x >= 0 else -region.flexion_lower
    d = region.deviation_upper if y >= 0 else -region.deviation_lower
    if rho == 0.0:
        return float(np.arctan2(rho, z)), float(min(f, d))
    boundary = np.arctan(1.0 / np.hypot(abs(x) / rho / np.tan(f), abs(y) / rho / np.tan(d)))
    return float(np.arctan2(rho, z)), float(boundary)


def region_inside(model: ArmModel | Chain, q: FloatArray, tolerance: float = 0.0) -> np.ndarray:
    """Whether configurations q (..., 7) are inside the wrist region, ``tolerance`` in its normalised margin."""
    region = wrist_region_of(model)
    x, y, z = np.moveaxis(region_directions(model, q), -1, 0)
    scale = 1.0 + tolerance
    f = np.where(x >= 0, region.flexion_upper, -region.flexion_lower)
    d = np.where(y >= 0, region.deviation_upper, -region.deviation_lower)
    # cot of the scaled range, 0 once the scaled range reaches 90 deg (then that direction bounds nothing)
    cot_f = 1.0 / np.tan(np.minimum(scale * f, np.pi / 2))
    cot_d = 1.0 / np.tan(np.minimum(scale * d, np.pi / 2))
    return np.asarray((z > 0) & ((x * cot_f) ** 2 + (y * cot_d) ** 2 <= z**2))
