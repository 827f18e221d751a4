"""A natural elbow posture for human arms: the swivel angle predicted by the Kim-Rosen criterion.

Kim, Miller, Byl, Abrams & Rosen (2012, IEEE TBME 59(6):1770) found in reaching tasks that "the swivel angle
is selected such that when the elbow joint is flexed, the palm points to the head", and predicted the
measured swivel angle within 5 deg by taking a stationary virtual target near the head centre; Kim & Rosen
(2015, J Intell Robot Syst) state the criterion as maximising the wrist's manipulability along the vector from
the wrist to that target.

With the shoulder an ideal ball joint (any angular velocity at unit cost) the wrist's velocity ellipsoid is
isotropic normal to the shoulder-wrist line except for the elbow's contribution, which lies in the arm plane;
the manipulability along a direction is therefore largest when that direction lies in the arm plane. So the
predicted elbow lies in the plane through the shoulder, the wrist and the head target, on the side away from
the head (elbow down and out for ordinary reaches): ``phi_natural = phi(head) + pi``. This closed form is our
derivation of the stated criterion; the papers' own formulas were not available to us (the tests check the
manipulability property).
"""

from __future__ import annotations

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.kinematics.swivel_angle import reference_direction
from swivel.models.human_arm import UPPER_ARM_RATIO, medial_sign
from swivel.solvers.angles import wrap_to_pi
from swivel.solvers.closed_form import require_srs

#: Head-centre offset from the shoulder centre as fractions of stature (medial, up): an approximation from
#: adult proportions (shoulder half-breadth ~0.12 H, head centre ~0.11 H above the shoulder), not a measured
#: value; pass ``head`` to use a subject's own.
HEAD_MEDIAL_RATIO = 0.12
HEAD_UP_RATIO = 0.11


def default_head(model: ArmModel) -> FloatArray:
    """Virtual head target [m] in the world frame of a built-in human arm (scaled by its upper arm)."""
    side = medial_sign(model)
    if side is None:
        raise InvalidInputError(
            "the natural objective needs a human-arm model, or an explicit head target [m] for other models"
        )
    height = require_srs(model).upper_arm / UPPER_ARM_RATIO
    return np.array([0.0, -side * HEAD_MEDIAL_RATIO * height, HEAD_UP_RATIO * height])


def natural_phi(model: ArmModel, poses: FloatArray, head: object = None) -> FloatArray:
    """Predicted natural swivel angle [rad] for hand poses (N, 4, 4) (see module docstring)."""
    geometry = require_srs(model)
    target = default_head(model) if head is None else np.asarray(head, dtype=float)
    if target.shape != (3,) or not np.all(np.isfinite(target)):
        raise InvalidInputError(f"head must be a finite 3-vector [m], got shape {target.shape}")
    frame7 = poses @ geometry.f7_inverse
    wrist = frame7[:, :3, :3] @ geometry.wrist_in_j7 + frame7[:, :3, 3]
    sw = wrist - geometry.shoulder
    m_hat = sw / np.linalg.norm(sw, axis=-1, keepdims=True)
    k_hat, _ = reference_direction(m_hat, model.up, model.points.fallback)
    head_offset = target - geometry.shoulder
    phi_head = np.arctan2(np.einsum("ni,ni->n", np.cross(k_hat, head_offset), m_hat), k_hat @ head_offset)
    return np.asarray(wrap_to_pi(phi_head + np.pi))
