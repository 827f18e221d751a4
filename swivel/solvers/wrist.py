"""The wrist region (:class:`~swivel.kinematics.model.WristRegion`): its frame, its kernel row, its margin.

Why this region. The AAOS ranges (flexion 80, extension 70, radial deviation 20, ulnar deviation 30 deg) are
measured one motion at a time from the neutral wrist; a box on the two wrist angles admits their corners
(full flexion with full ulnar deviation), which a wrist cannot take. The region bounds instead where the
forearm's long axis points as seen from the hand, ``v``, with one quarter-ellipse cone per quadrant: in the
region frame (z: v at neutral, x: the way flexion tilts it, y: the way ulnar deviation tilts it) inside
means ``(v_x / tan F)^2 + (v_y / tan D)^2 <= v_z^2``, v_z > 0, with F, D the quadrant's AAOS ranges. A pure
flexion f tilts v by f in the x direction (joint 6 is perpendicular to the forearm axis), so v_x / v_z =
tan f and the boundary is f = F: on the principal axes the region is exactly the AAOS ranges, between them
its boundary interpolates elliptically. v depends on q6 and q7 only (not on the pronation q5), and along the
self-motion at a fixed hand pose it is affine in (sin phi, cos phi), so every crossing of the boundary is a
root of a quartic (``wrist_kernel``) and the feasible swivel-angle intervals stay exact.

The margin is ``1 - s*``, s* the scale of the limits whose region's boundary passes through v: 1 at neutral,
0 on the boundary, ``1 - f / F`` on the flexion axis (the angle over its range, like a joint's margin), and
its level sets are the regions with the limits scaled, so ``max_margin``'s exact level sets hold for it too.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from swivel.errors import InvalidModelError
from swivel.kinematics.chain import Chain, as_chain
from swivel.kinematics.model import ArmModel, WristRegion
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import require_srs
from swivel.solvers.wrist_kernel import (
    REGION_COLUMNS,
    W_H,
    W_LIMITS,
    W_OFFSETS,
    W_P,
    W_Q,
    region_margin_batch,
)

#: The region frame must be orthonormal to this (joints 6 and 7 perpendicular to each other and to joint 5).
FRAME_TOLERANCE = 1e-9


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
    triple = require_srs(model).wrist_triple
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


@lru_cache(maxsize=512)
def region_row(model: ArmModel | Chain) -> FloatArray:
    """The region's columns of its coupled-table row (layout in ``wrist_kernel``), shape (REGION_COLUMNS,)."""
    region = _region(model)
    triple = require_srs(model).wrist_triple
    row = np.zeros(REGION_COLUMNS)
    row[W_P : W_P + 3] = triple.p1.T[:, 2]
    row[W_H : W_H + 9] = triple.p2.T.ravel()
    row[W_Q : W_Q + 9] = region_frame(model).ravel()
    row[W_OFFSETS : W_OFFSETS + 2] = as_chain(model).offsets[5:7]
    row[W_LIMITS : W_LIMITS + 4] = (
        region.flexion_upper,
        -region.flexion_lower,
        region.deviation_upper,
        -region.deviation_lower,
    )
    row.flags.writeable = False
    return row


def _region(model: ArmModel | Chain) -> WristRegion:
    if model.wrist_region is None:
        raise InvalidModelError(f"model {model.name!r} has no wrist region")
    return model.wrist_region


def region_directions(model: ArmModel | Chain, q: FloatArray) -> FloatArray:
    """v, the forearm axis seen from the hand, in the region frame, for configurations q (..., 7): (..., 3)."""
    q = np.asarray(q, dtype=float)
    triple = require_srs(model).wrist_triple
    t6, t7 = q[..., 5] + as_chain(model).offsets[5], q[..., 6] + as_chain(model).offsets[6]
    a = triple.p1.T[:, 2]
    c6, s6 = np.cos(t6), np.sin(t6)
    a6 = np.stack([c6 * a[0] + s6 * a[1], -s6 * a[0] + c6 * a[1], np.full_like(t6, a[2])], axis=-1)
    b = a6 @ triple.p2  # P2^T a, row vectors
    c7, s7 = np.cos(t7), np.sin(t7)
    w = np.stack([c7 * b[..., 0] + s7 * b[..., 1], -s7 * b[..., 0] + c7 * b[..., 1], b[..., 2]], axis=-1)
    return np.asarray(w @ region_frame(model).T)


def region_margins(model: ArmModel | Chain, q: FloatArray) -> FloatArray:
    """The region's normalised margins (...,) of configurations q (..., 7) (1 neutral, 0 on the boundary)."""
    q = np.asarray(q, dtype=float)
    flat = q.reshape(-1, q.shape[-1])
    out = np.empty(flat.shape[0])
    region_margin_batch(np.ascontiguousarray(flat[:, 5]), np.ascontiguousarray(flat[:, 6]), region_row(model), out)
    return out.reshape(q.shape[:-1])


def region_within(model: ArmModel | Chain, q: FloatArray, tolerance: float = 0.0) -> np.ndarray:
    """Whether configurations q (..., 7) are inside the wrist region (``tolerance``: of the normalised margin)."""
    return np.asarray(region_margins(model, q) >= -tolerance)


def region_tilt(model: ArmModel | Chain, q: FloatArray) -> tuple[float, float]:
    """(tilt, boundary) [rad] of one configuration q (7,): the forearm axis's angle from neutral seen from the
    hand, and the region's boundary angle in the same direction (for messages: inside when tilt <= boundary)."""
    region = _region(model)
    x, y, z = region_directions(model, q)
    rho = float(np.hypot(x, y))
    f = region.flexion_upper if x >= 0 else -region.flexion_lower
    d = region.deviation_upper if y >= 0 else -region.deviation_lower
    if rho == 0.0:
        return float(np.arctan2(rho, z)), float(min(f, d))
    boundary = np.arctan(1.0 / np.hypot(abs(x) / rho / np.tan(f), abs(y) / rho / np.tan(d)))
    return float(np.arctan2(rho, z)), float(boundary)
