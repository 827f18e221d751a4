"""Which joints (and coupled combinations) of a configuration are outside their limits, and by how much."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.kinematics.model import ArmModel, coupled_inside
from swivel.kinematics.rotations import FloatArray

#: Joint values beyond this size [rad] are probably degrees sent as radians (a full turn is 6.28 rad).
DEGREES_HINT_SIZE = 2.0 * np.pi


@dataclass(frozen=True)
class Violation:
    """One limit broken by a configuration.

    Attributes:
        name: Joint name, or the coupled limit's name.
        joint: 1-based joint index, None for a coupled limit.
        value: The joint value, or the combination wrapped next to its bounds [rad].
        lower, upper: The limits [rad] (None when unlimited).
    """

    name: str
    joint: int | None
    value: float
    lower: float | None
    upper: float | None


def _bound(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None


def violations(model: ArmModel, q: FloatArray, tolerance: float = 1e-10) -> list[Violation]:
    """The limits configuration ``q`` (7,) [rad] breaks, joints first, then coupled limits."""
    q = np.asarray(q, dtype=float)
    out = [
        Violation(joint.name, index + 1, float(q[index]), _bound(joint.lower), _bound(joint.upper))
        for index, joint in enumerate(model.joints)
        if not joint.lower - tolerance <= q[index] <= joint.upper + tolerance
    ]
    for limit in model.coupled_limits:
        if not coupled_inside(limit, q, tolerance):
            value = float(limit.value(q))
            # report the wrap of the value nearer the bounds: below lower rather than far above upper
            nearer = value - 2 * np.pi if value - limit.upper > limit.lower + 2 * np.pi - value else value
            out.append(Violation(limit.name, None, nearer, limit.lower, limit.upper))
    if model.wrist_region is not None:
        from swivel.kinematics.wrist_region import region_inside, region_tilt

        if not region_inside(model, q, tolerance):
            # the wrist's tilt from neutral against the region's boundary in that direction
            tilt, boundary = region_tilt(model, q)
            out.append(Violation(model.wrist_region.name, None, tilt, 0.0, boundary))
    return out


def degrees_hint(q: FloatArray) -> str | None:
    """A hint when joint values look like degrees sent as radians (any |q_j| above a full turn)."""
    q = np.asarray(q, dtype=float)
    if np.any(np.abs(q) > DEGREES_HINT_SIZE):
        return f"joint values are in radians; {np.abs(q).max():.6g} is more than a full turn (degrees sent as radians?)"
    return None


def describe(items: list[Violation], degrees: bool = False) -> str:
    """``elbow_flexion = 160 outside [0, 150] deg; ...`` (degrees if ``degrees``, else rad)."""
    scale, unit = (180.0 / np.pi, "deg") if degrees else (1.0, "rad")

    def show(value: float | None, unlimited: str) -> str:
        return unlimited if value is None else f"{value * scale:.6g}"

    return "; ".join(
        f"{v.name} = {v.value * scale:.6g} outside [{show(v.lower, '-inf')}, {show(v.upper, 'inf')}] {unit}"
        for v in items
    )
