"""KUKA LBR iiwa 7 R800 and 14 R820 in standard DH, flange as tool.

Dimensions (KUKA LBR iiwa specification): iiwa 7: d1 0.340, d3 0.400, d5 0.400, flange 0.126 m;
iiwa 14: d1 0.360, d3 0.420, d5 0.400, flange 0.126 m. Twists -90, 90, 90, -90, -90, 90, 0 deg: the arm is
straight up at q = 0. Joint limits +-170, 120, 170, 120, 170, 120, 175 deg; velocity limits from the
manufacturer's data sheets (iiwa 14: 85, 85, 100, 75, 130, 135, 135 deg/s; iiwa 7: 98, 98, 100, 130, 140,
180, 180 deg/s).
"""

from __future__ import annotations

import numpy as np

from swivel.kinematics.model import ArmModel, Joint
from swivel.kinematics.rotations import homogeneous

_ALPHAS_DEG = (-90.0, 90.0, 90.0, -90.0, -90.0, 90.0, 0.0)
_LIMITS_DEG = (170.0, 120.0, 170.0, 120.0, 170.0, 120.0, 175.0)
FLANGE = 0.126

_VARIANTS = {
    "kuka-iiwa7": ("KUKA LBR iiwa 7 R800", (0.340, 0.400, 0.400), (98, 98, 100, 130, 140, 180, 180)),
    "kuka-iiwa14": ("KUKA LBR iiwa 14 R820", (0.360, 0.420, 0.400), (85, 85, 100, 75, 130, 135, 135)),
}


def kuka_iiwa(model_id: str) -> ArmModel:
    """``kuka-iiwa7`` or ``kuka-iiwa14``."""
    name, (d1, d3, d5), velocity_deg = _VARIANTS[model_id]
    d = (d1, 0.0, d3, 0.0, d5, 0.0, 0.0)
    joints = tuple(
        Joint(
            name=f"A{i + 1}",
            a=0.0,
            alpha=float(np.radians(alpha)),
            d=di,
            lower=-float(np.radians(limit)),
            upper=float(np.radians(limit)),
            velocity=float(np.radians(v)),
        )
        for i, (alpha, di, limit, v) in enumerate(zip(_ALPHAS_DEG, d, _LIMITS_DEG, velocity_deg, strict=True))
    )
    return ArmModel(
        name=name,
        dh_convention="standard",
        joints=joints,
        tool=homogeneous(translation=np.array([0.0, 0.0, FLANGE])),
        id=model_id,
        description=f"{name}, standard DH, flange frame as tool; base at the robot's mounting flange.",
    )


KUKA_IDS = tuple(_VARIANTS)
