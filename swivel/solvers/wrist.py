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

from swivel.kinematics.chain import Chain, as_chain
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.kinematics.wrist_region import region_directions, region_frame, region_inside, region_tilt, wrist_region_of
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


@lru_cache(maxsize=512)
def region_row(model: ArmModel | Chain) -> FloatArray:
    """The region's columns of its coupled-table row (layout in ``wrist_kernel``), shape (REGION_COLUMNS,)."""
    region = wrist_region_of(model)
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


def region_margins(model: ArmModel | Chain, q: FloatArray) -> FloatArray:
    """The region's normalised margins (...,) of configurations q (..., 7) (1 neutral, 0 on the boundary)."""
    q = np.asarray(q, dtype=float)
    flat = q.reshape(-1, q.shape[-1])
    out = np.empty(flat.shape[0])
    region_margin_batch(np.ascontiguousarray(flat[:, 5]), np.ascontiguousarray(flat[:, 6]), region_row(model), out)
    return out.reshape(q.shape[:-1])


#: The region's predicate is defined once, in the kinematics layer (numpy); ``region_margins`` >= 0 agrees with it.
region_within = region_inside
__all__ = ["region_directions", "region_frame", "region_margins", "region_row", "region_tilt", "region_within"]
