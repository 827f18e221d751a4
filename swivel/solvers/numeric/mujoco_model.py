"""A MuJoCo model of any :class:`Chain`, built once per chain (MJCF text, compiled and cached).

Body i sits in body i-1 (the world for i = 1) at ``F_{i-1} R(a_i, o_i)``, with a hinge about ``a_i`` through
its origin, so that the hinge at ``qpos_i = q_i`` makes body i's frame ``... F_{i-1} R(a_i, q_i + o_i)``:
exactly the chain's product. A site ``hand`` in the last body at ``F_n`` is the hand (tool) frame. Bodies get
a nominal inertia (MuJoCo needs one for moving bodies); kinematics does not depend on it.
"""

from __future__ import annotations

from functools import lru_cache

import mujoco
import numpy as np

from swivel.kinematics.chain import require_uncoupled
from swivel.kinematics.rotations import FloatArray, matrix_to_quaternion
from swivel.solvers.numeric.chain import Chain, axis_rotation

#: Name of the hand (tool) site.
HAND_SITE = "hand"


def mujoco_joint_name(index: int) -> str:
    """The MJCF name of joint ``index`` (0-based): ``j1``... (user joint names may not be valid XML)."""
    return f"j{index + 1}"


def _numbers(values: FloatArray) -> str:
    return " ".join(repr(float(v)) for v in values)  # repr: full double precision in the MJCF text


def _placement(transform: FloatArray) -> str:
    return f'pos="{_numbers(transform[:3, 3])}" quat="{_numbers(matrix_to_quaternion(transform[:3, :3]))}"'


def chain_mjcf(chain: Chain) -> str:
    """MJCF text of ``chain`` (joints ``j1..jn``, a site ``hand`` at the tool frame)."""
    lines = ['<mujoco model="swivel chain">', '  <compiler angle="radian" autolimits="false"/>', "  <worldbody>"]
    indent = "    "
    for i in range(chain.dof):
        placement = chain.fixed[i] @ axis_rotation(chain.axes[i], float(chain.offsets[i]))
        lower, upper = chain.lower[i], chain.upper[i]
        # MuJoCo needs range[0] < range[1]: a fixed joint (lower == upper) is held by a zero velocity limit instead
        # (swivel.solvers.numeric.mink_ik), and its start is its one value.
        limited = bool(np.isfinite(lower) and np.isfinite(upper) and lower < upper)
        limits = f'limited="true" range="{_numbers(np.array([lower, upper]))}"' if limited else 'limited="false"'
        lines += [
            f'{indent}<body name="link{i + 1}" {_placement(placement)}>',
            f'{indent}  <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>',
            f'{indent}  <joint name="{mujoco_joint_name(i)}" type="hinge" axis="{_numbers(chain.axes[i])}" {limits}/>',
        ]
        indent += "  "
    lines.append(f'{indent}<site name="{HAND_SITE}" {_placement(chain.fixed[chain.dof])}/>')
    for _ in range(chain.dof):
        indent = indent[:-2]
        lines.append(f"{indent}</body>")
    lines += ["  </worldbody>", "</mujoco>"]
    return "\n".join(lines)


@lru_cache(maxsize=128)
def mujoco_model(chain: Chain) -> mujoco.MjModel:
    """The compiled MuJoCo model of ``chain`` (once per chain; read-only, shared across threads)."""
    require_uncoupled(chain, "mink")
    return mujoco.MjModel.from_xml_string(chain_mjcf(chain))


def mujoco_hand_pose(chain: Chain, q: FloatArray) -> FloatArray:
    """``transform_hand_to_world`` (4, 4) [m] by MuJoCo's own forward kinematics (used to check the model)."""
    model = mujoco_model(chain)
    data = mujoco.MjData(model)
    data.qpos[:] = q
    mujoco.mj_kinematics(model, data)
    site = model.site(HAND_SITE).id
    out = np.eye(4)
    out[:3, :3] = data.site_xmat[site].reshape(3, 3)
    out[:3, 3] = data.site_xpos[site]
    return out
