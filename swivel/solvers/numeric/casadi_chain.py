"""A chain's forward kinematics and Jacobian as CasADi functions, built once per chain and cached.

The functions are SX (scalar) graphs: calling them on SX symbols inlines them into an NLP, which is what
``swivel.solvers.numeric.ipopt`` does. Built per :class:`Chain` object (``lru_cache`` on identity; a DH model
maps to one chain object), never per request.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import casadi as ca
import numpy as np

from swivel.kinematics.chain import axis_frames, require_uncoupled
from swivel.kinematics.rotations import axis_rotation_entries
from swivel.solvers.numeric.chain import Chain


@dataclass(frozen=True, eq=False)
class CasadiChain:
    """CasADi functions of one chain.

    Attributes:
        fk: ``q [rad] (n) -> transform_hand_to_world (4x4) [m]``.
        jacobian: ``q -> J (6 x n)``: rows 0-2 map joint rates to the hand's linear velocity [m/s], rows 3-5 to
            its angular velocity [rad/s], both in the world frame.
        fk_jacobian: ``q -> (transform_hand_to_world, J)`` in one call (one Python round trip per Newton step).
        arm_points: For 7-joint chains, ``q -> (shoulder, elbow, wrist)`` [m] in the world (the points the swivel
            angle is defined by, see ``swivel.kinematics.srs``); None for other chains.
    """

    fk: ca.Function
    jacobian: ca.Function
    fk_jacobian: ca.Function
    arm_points: ca.Function | None


def _rotation(axis: np.ndarray, angle: ca.SX) -> ca.SX:
    """4x4 SX rotation about a constant unit ``axis`` by a symbolic ``angle`` (Rodrigues)."""
    x, y, z = (float(v) for v in axis)
    entries = axis_rotation_entries(x, y, z, ca.cos(angle), ca.sin(angle))
    out = ca.SX.eye(4)
    for index, entry in enumerate(entries):
        out[index // 3, index % 3] = entry
    return out


def symbolic_frames(chain: Chain, q: ca.SX) -> tuple[list[ca.SX], ca.SX]:
    """The joint frames (each just after its joint's rotation) and the hand pose, as SX 4x4 expressions."""
    transform = ca.SX(chain.fixed[0])
    frames = []
    for i in range(chain.dof):
        transform = transform @ _rotation(chain.axes[i], q[i] + float(chain.offsets[i]))
        frames.append(transform)
        transform = transform @ ca.SX(chain.fixed[i + 1])
    return frames, transform


#: Below this 1 - cos(angle) the rotation-vector scale angle / sin(angle) is its series (error < 1e-17).
_SERIES_BELOW = 1e-4
#: 1 - cos(angle) is capped at 2 - this (angle about pi - 1.4e-5 rad): angle / sin(angle) stays finite at pi.
_NEAR_PI = 1e-10


def symbolic_rotation_vector(rotation: ca.SX) -> ca.SX:
    """The rotation vector (axis times angle [rad]) of a 3x3 SX rotation, smooth through the identity.

    ``w = angle / sin(angle) * vee((R - R^T) / 2)`` with ``cos(angle) = (trace R - 1) / 2``. The scale is a
    function of ``x = 1 - cos(angle)`` only: its series ``1 + x/3 + 2x^2/15 + 2x^3/35`` below
    :data:`_SERIES_BELOW` (so the value and its first and second derivatives are finite and exact at the
    identity), ``acos(1 - x) / sqrt(2x - x^2)`` above. Accuracy (measured against scipy's rotation vector):
    round-off (< 1e-15 rad) up to 2 rad; toward pi the vee part shrinks like sin(angle) and its round-off is
    amplified, an error of about ``1e-16 / (pi - angle)^2`` rad (3e-14 at 3 rad, 6e-11 at 3.14 rad, 3e-9 at
    pi - 1e-4); within about 1.4e-5 rad of pi (:data:`_NEAR_PI`) the scale is capped and the vector is wrong
    (too short; 0 at exactly pi, where w and -w are the same rotation anyway). The derivatives grow like
    ``1 / (pi - angle)`` there. Solvers must therefore judge their results with an exact rotation vector
    (``swivel.solvers.numeric.chain.rotation_vector``).
    """
    vee = 0.5 * ca.vertcat(
        rotation[2, 1] - rotation[1, 2], rotation[0, 2] - rotation[2, 0], rotation[1, 0] - rotation[0, 1]
    )
    x = 1 - 0.5 * (rotation[0, 0] + rotation[1, 1] + rotation[2, 2] - 1)
    x = ca.fmin(ca.fmax(x, 0), 2 - _NEAR_PI)
    series = 1 + x / 3 + 2 * x**2 / 15 + 2 * x**3 / 35
    exact = ca.acos(1 - x) / ca.sqrt(2 * x - x**2)  # if_else drops this branch's NaN at x = 0
    return ca.if_else(x < _SERIES_BELOW, series, exact) * vee


@lru_cache(maxsize=128)
def casadi_chain(chain: Chain) -> CasadiChain:
    """Build (once per chain) the FK, Jacobian and arm-point functions (InvalidModelError for coupled joints)."""
    require_uncoupled(chain, "numeric (IPOPT, Newton)")
    q = ca.SX.sym("q", chain.dof)
    frames, hand = symbolic_frames(chain, q)
    fk = ca.Function("fk", [q], [hand], ["q"], ["transform_hand_to_world"])
    columns = []
    for i, frame in enumerate(frames):
        # The joint frame's rotation maps the axis (given in the frame before it) to the world: R_i a_i.
        omega = frame[:3, :3] @ ca.DM(chain.axes[i])
        columns.append(ca.vertcat(ca.cross(omega, hand[:3, 3] - frame[:3, 3]), omega))
    jacobian = ca.Function("jacobian", [q], [ca.horzcat(*columns)], ["q"], ["J"])
    fk_jacobian = ca.Function("fk_jacobian", [q], [hand, ca.horzcat(*columns)], ["q"], ["transform_hand_to_world", "J"])
    arm_points = None
    points = chain.points
    if points is not None:
        # The points are placed in the z-form's joint frames, which are the chain's frames times A_i.
        z_frames = axis_frames(chain.axes)

        def world(frame: ca.SX, joint: int, local: np.ndarray) -> ca.SX:
            local = local if z_frames is None else z_frames[joint] @ local
            return frame[:3, :3] @ ca.DM(local) + frame[:3, 3]

        arm_points = ca.Function(
            "arm_points",
            [q],
            [
                world(frames[1], 1, points.shoulder_in_j2),
                world(frames[3], 3, points.elbow_in_j4),
                world(frames[5], 5, points.wrist_in_j6),
            ],
            ["q"],
            ["shoulder", "elbow", "wrist"],
        )
    return CasadiChain(fk=fk, jacobian=jacobian, fk_jacobian=fk_jacobian, arm_points=arm_points)
