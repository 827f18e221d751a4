"""The mirror image of an arm across the XZ plane of its world frame (y -> -y): a left arm's right twin.

With ``S = diag(1, -1, 1)`` the mirrored arm satisfies ``T_mirror(q) = S T(q) S`` for every q, joint values
unchanged: a joint value means the same motion on both sides. Since ``S Rz(t) S = Rz(-t)`` and
``S Rx(a) S = Rx(-a)``, and ``Rz(-t) = Rx(pi) Rz(t) Rx(pi)``, each DH row keeps ``a`` and its offset and
negates ``alpha`` and ``d``; the leftover ``Rx(pi)`` at each end goes into the base and the tool.
The hand frame stays right-handed: its x and z axes are mirrored, its y axis is minus the mirrored y.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import homogeneous

#: The reflection y -> -y (4x4).
MIRROR_Y = np.diag([1.0, -1.0, 1.0, 1.0])


def mirror_model(model: ArmModel, name: str, model_id: str | None, description: str) -> ArmModel:
    """``model`` reflected across its world XZ plane (see the module docstring); limits are unchanged."""
    flip = homogeneous(np.diag([1.0, -1.0, -1.0]))  # Rx(pi), exact
    joints = tuple(replace(j, alpha=-j.alpha, d=-j.d) for j in model.joints)
    return ArmModel(
        name=name,
        dh_convention=model.dh_convention,
        joints=joints,
        base=MIRROR_Y @ model.base @ MIRROR_Y @ flip,
        tool=flip @ MIRROR_Y @ model.tool @ MIRROR_Y,
        up=MIRROR_Y[:3, :3] @ model.up,
        id=model_id,
        description=description,
        coupled_limits=model.coupled_limits,
        wrist_region=model.wrist_region,
    )
