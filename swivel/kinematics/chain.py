"""The one representation of a serial chain of revolute joints, and its forward kinematics (defined once here).

``transform_hand_to_world = F_0 R(a_1, q_1 + o_1) F_1 R(a_2, q_2 + o_2) ... R(a_n, q_n + o_n) F_n`` with
constant transforms ``F_i`` [m], unit joint axes ``a_i`` (in the frame just before the joint's rotation), offsets
``o_i`` [rad] and 6 to 10 joints. Every model is one: a DH :class:`~swivel.kinematics.model.ArmModel` (standard
or modified rows, 7 joints) gives its chain as ``model.chain`` (``a_i = +z``, the fused transforms), a URDF file
gives one with arbitrary axes and origins (``swivel.solvers.numeric.urdf``). ``Chain.arm`` keeps the DH model a
chain came from: the swivel angle and the closed form need its SRS geometry.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError, InvalidModelError
from swivel.kinematics.model import MAX_ANGLE, ArmModel
from swivel.kinematics.pose import MAX_POSITION
from swivel.kinematics.rotations import FloatArray, axis_rotation_entries

#: Accepted numbers of joints.
MIN_JOINTS, MAX_JOINTS = 6, 10
#: Velocity limit [rad/s] assumed for joints that declare none (differential IK needs one).
DEFAULT_VELOCITY = np.pi


@dataclass(frozen=True, eq=False)
class Chain:
    """A serial revolute chain (compared and hashed by identity, so caches key on the object).

    Attributes:
        name: Human-readable name.
        joint_names: One name per joint.
        fixed: ``F_0..F_n``, shape (n+1, 4, 4) [m]: ``F_0`` is in the world frame, ``F_n`` ends at the hand.
        axes: Unit joint axes, shape (n, 3), each in the frame just before its rotation.
        offsets: Constant added to each joint value [rad], shape (n,).
        lower, upper: Position limits [rad], shape (n,) (+-inf allowed).
        velocity: Velocity limits [rad/s], shape (n,) (:data:`DEFAULT_VELOCITY` where none was given).
        arm: The DH model the chain came from, if any (SRS models use it for phi and the closed form).
    """

    name: str
    joint_names: tuple[str, ...]
    fixed: FloatArray
    axes: FloatArray
    offsets: FloatArray
    lower: FloatArray
    upper: FloatArray
    velocity: FloatArray
    arm: ArmModel | None = None

    def __post_init__(self) -> None:
        n = len(self.joint_names)
        if not MIN_JOINTS <= n <= MAX_JOINTS:
            raise InvalidModelError(f"a chain needs {MIN_JOINTS} to {MAX_JOINTS} revolute joints, got {n}")
        shapes = {
            "fixed": (self.fixed, (n + 1, 4, 4)),
            "axes": (self.axes, (n, 3)),
            "offsets": (self.offsets, (n,)),
            "lower": (self.lower, (n,)),
            "upper": (self.upper, (n,)),
            "velocity": (self.velocity, (n,)),
        }
        for label, (value, shape) in shapes.items():
            if np.shape(value) != shape:
                raise InvalidModelError(f"chain {label} must have shape {shape}, got {np.shape(value)}")
        if not (np.all(np.isfinite(self.fixed)) and np.all(np.isfinite(self.axes))):
            raise InvalidModelError("chain transforms and axes must be finite")
        if np.any(np.abs(self.fixed[:, :3, 3]) > 2 * MAX_POSITION):  # a frame offset plus links: FK stays finite
            raise InvalidModelError(f"chain link offsets must not exceed {2 * MAX_POSITION:g} m")
        if not np.allclose(np.linalg.norm(self.axes, axis=1), 1.0, atol=1e-9):
            raise InvalidModelError("chain joint axes must be unit vectors")
        if np.any(np.isnan(self.lower) | np.isnan(self.upper)) or np.any(self.lower > self.upper):
            raise InvalidModelError("chain limits must satisfy lower <= upper")
        for index, (lower, upper) in enumerate(zip(self.lower, self.upper, strict=True)):
            # As for DH models: beyond this nothing is meaningful and the start sampler's ranges overflow.
            for limit in (lower, upper):
                if np.isfinite(limit) and abs(limit) > MAX_ANGLE:
                    raise InvalidModelError(
                        f"joint {index + 1} ({self.joint_names[index]}): limit {limit:.6g} rad exceeds {MAX_ANGLE:g} "
                        "in size (an unlimited joint is continuous in URDF, or has no limit in DH)"
                    )

    @property
    def dof(self) -> int:
        """Number of joints."""
        return len(self.joint_names)

    @property
    def srs(self) -> bool:
        """Whether the chain is an SRS DH model (phi and the closed form apply)."""
        return self.arm is not None and self.arm.srs is not None

    def centre(self) -> FloatArray:
        """Middle of each joint's limits [rad] (0 for unlimited joints), shape (n,)."""
        finite = np.isfinite(self.lower) & np.isfinite(self.upper)
        return np.where(finite, 0.5 * (np.where(finite, self.lower, 0) + np.where(finite, self.upper, 0)), 0.0)

    def sample_bounds(self) -> tuple[FloatArray, FloatArray]:
        """Limits with unlimited sides replaced by +-pi [rad] (for random starts)."""
        low = np.where(np.isfinite(self.lower), self.lower, -np.pi)
        return low, np.where(np.isfinite(self.upper), self.upper, np.pi)


def axis_rotation(axis: FloatArray, angle: float) -> FloatArray:
    """4x4 rotation by ``angle`` [rad] about the unit ``axis`` through the origin (Rodrigues)."""
    x, y, z = axis
    e = axis_rotation_entries(x, y, z, np.cos(angle), np.sin(angle))
    out = np.eye(4)
    out[:3, :3] = [[e[0], e[1], e[2]], [e[3], e[4], e[5]], [e[6], e[7], e[8]]]
    return out


def axis_rotations(axis: FloatArray, angles: FloatArray) -> FloatArray:
    """4x4 rotations (N, 4, 4) about one unit ``axis`` by each of ``angles`` (N,) [rad] (vectorised Rodrigues)."""
    x, y, z = axis
    out = np.zeros((angles.shape[0], 4, 4))
    for index, entry in enumerate(axis_rotation_entries(x, y, z, np.cos(angles), np.sin(angles))):
        out[:, index // 3, index % 3] = entry
    out[:, 3, 3] = 1.0
    return out


def chain_forward_batch(chain: Chain, q: FloatArray) -> FloatArray:
    """``transform_hand_to_world`` (N, 4, 4) [m] for configurations ``q`` (N, n) [rad].

    The one definition of forward kinematics, ``F_0 R(a_1, q_1 + o_1) F_1 ... R(a_n, q_n + o_n) F_n``; the
    compiled kernels (``swivel.kinematics.kernels.chain_pose`` for DH chains, the Newton kernel) and the CasADi
    graph (``swivel.solvers.numeric.casadi_chain``) are tested against it (``tests/test_fk_forms.py``)."""
    transform = np.broadcast_to(chain.fixed[0], (q.shape[0], 4, 4))
    for i in range(chain.dof):
        transform = transform @ axis_rotations(chain.axes[i], q[:, i] + chain.offsets[i]) @ chain.fixed[i + 1]
    return np.asarray(transform)


def validated_q(chain: Chain, q: object, what: str = "q") -> FloatArray:
    """Joint values [rad] of shape (n,), finite, or InvalidInputError naming the expected size."""
    array = np.asarray(q, dtype=float)
    if array.shape != (chain.dof,):
        raise InvalidInputError(f"{what} must have {chain.dof} values (one per joint), got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise InvalidInputError(f"{what} contains a non-finite number (NaN or Infinity)")
    return array


def chain_forward(chain: Chain, q: FloatArray) -> FloatArray:
    """``transform_hand_to_world`` (4, 4) [m] of the chain at ``q`` [rad]: :func:`chain_forward_batch` for one
    configuration, with 4x4 products instead of stacks (a third of the time; tested equal)."""
    transform = chain.fixed[0].copy()
    for i in range(chain.dof):
        transform = transform @ axis_rotation(chain.axes[i], float(q[i] + chain.offsets[i])) @ chain.fixed[i + 1]
    return np.asarray(transform)


def chain_of(model: ArmModel) -> Chain:
    """The chain of a DH model (fused transforms, z axes); use ``model.chain``, built once per model object."""
    velocity = np.array([DEFAULT_VELOCITY if j.velocity is None else j.velocity for j in model.joints])
    return Chain(
        name=model.name,
        joint_names=tuple(model.joint_names),
        fixed=np.array(model.fused_transforms),
        axes=np.tile([0.0, 0.0, 1.0], (model.dof, 1)),
        offsets=np.array(model.theta_offsets),
        lower=np.array(model.lower),
        upper=np.array(model.upper),
        velocity=velocity,
        arm=model,
    )
