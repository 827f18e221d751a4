"""Franka Emika Panda in modified (Craig) DH, flange as tool: a 7R arm that is not SRS (offset elbow and wrist).

From Franka's published kinematics: a = 0, 0, 0, 0.0825, -0.0825, 0, 0.088 m; d = 0.333, 0, 0.316, 0, 0.384,
0, 0 m; alpha = 0, -90, 90, 90, -90, 90, 90 deg; flange 0.107 m along z of the last frame. Limits [rad]:
q1 +-2.8973, q2 +-1.7628, q3 +-2.8973, q4 -3.0718..-0.0698, q5 +-2.8973, q6 -0.0175..3.7525, q7 +-2.8973;
velocity limits 2.175 (q1-q4) and 2.61 rad/s (q5-q7).

Not registered as a built-in id: the closed-form routes and the start-up warm-up iterate over the built-ins
and assume SRS. Use :func:`franka_panda` in Python or :data:`FRANKA_PANDA_SPEC` as an inline model.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from swivel.kinematics.model import ArmModel, Joint
from swivel.kinematics.rotations import homogeneous

_A = (0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088)
_D = (0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0)
_ALPHA_DEG = (0.0, -90.0, 90.0, 90.0, -90.0, 90.0, 90.0)
_LIMITS = (
    (-2.8973, 2.8973),
    (-1.7628, 1.7628),
    (-2.8973, 2.8973),
    (-3.0718, -0.0698),
    (-2.8973, 2.8973),
    (-0.0175, 3.7525),
    (-2.8973, 2.8973),
)
_VELOCITY = (2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61)
FLANGE = 0.107

#: The Panda as an inline model specification (``load_model(FRANKA_PANDA_SPEC)``, or the API's ``model``).
FRANKA_PANDA_SPEC: dict[str, Any] = {
    "name": "Franka Emika Panda",
    "dh_convention": "modified",
    "joints": [
        {
            "name": f"panda_joint{i + 1}",
            "a": a,
            "alpha": float(np.radians(alpha)),
            "d": d,
            "lower": lo,
            "upper": hi,
            "velocity": v,
        }
        for i, (a, alpha, d, (lo, hi), v) in enumerate(zip(_A, _ALPHA_DEG, _D, _LIMITS, _VELOCITY, strict=True))
    ],
    "tool": {"matrix": homogeneous(translation=np.array([0.0, 0.0, FLANGE])).tolist()},
}


def franka_panda() -> ArmModel:
    """The Franka Emika Panda (modified DH, flange frame as tool)."""
    joints = tuple(
        Joint(j["name"], j["a"], j["alpha"], j["d"], 0.0, j["lower"], j["upper"], j["velocity"])
        for j in FRANKA_PANDA_SPEC["joints"]
    )
    return ArmModel(
        name="Franka Emika Panda",
        dh_convention="modified",
        joints=joints,
        tool=homogeneous(translation=np.array([0.0, 0.0, FLANGE])),
        description="Franka Emika Panda, modified DH, flange frame as tool (not SRS).",
    )
