"""The one representation of a serial chain of revolute joints, and its forward kinematics (defined once here).

``transform_hand_to_world = F_0 R(a_1, q_1 + o_1) F_1 R(a_2, q_2 + o_2) ... R(a_n, q_n + o_n) F_n`` with
constant transforms ``F_i`` [m], unit joint axes ``a_i`` (in the frame just before the joint's rotation), offsets
``o_i`` [rad] and 6 to 10 joints. Every model is one: a DH :class:`~swivel.kinematics.model.ArmModel` (standard
or modified rows, 7 joints) is a description that builds its chain, ``model.chain`` (``a_i = +z``, the fused
transforms); a URDF file gives one with arbitrary axes and origins (``swivel.solvers.numeric.urdf``).

What a chain *is* comes from its geometry, whatever described it: :attr:`Chain.srs` is the SRS structure (three
intersecting shoulder axes, an elbow axis, three intersecting wrist axes, ``swivel.kinematics.srs``) detected
from the axes, or None; :attr:`Chain.points` places the shoulder, elbow and wrist of any 7-joint chain (the
swivel angle's points). A chain points at no other object.

Coupled joints (:class:`Coupling`): a joint whose angle is a polynomial of another joint's, e.g. a four-bar knee.
FK honours them (the coupled joint's entry of ``q`` is ignored and replaced); the IK solvers do not support them
yet and refuse such a chain (:func:`require_uncoupled`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from swivel.errors import InvalidInputError, InvalidModelError
from swivel.kinematics.model import MAX_ANGLE, ArmModel, CoupledLimit, WristRegion
from swivel.kinematics.pose import MAX_POSITION
from swivel.kinematics.rotations import FloatArray, axis_rotation_entries

if TYPE_CHECKING:
    from swivel.kinematics.srs import ChainPoints, SRSGeometry

#: Accepted numbers of joints.
MIN_JOINTS, MAX_JOINTS = 6, 10
#: Velocity limit [rad/s] assumed for joints that declare none (differential IK needs one).
DEFAULT_VELOCITY = np.pi


@dataclass(frozen=True)
class Coupling:
    """A coupled joint: ``q[joint] = sum_k coefficients[k] * q[source]**k`` [rad] (a polynomial of another joint).

    Example: a four-bar knee whose tibial rotation follows flexion, ``Coupling(joint=3, source=2,
    coefficients=(0.0, 0.1, -0.02))``. The source must be a free (uncoupled) joint.

    Attributes:
        joint: 0-based index of the driven joint.
        source: 0-based index of the joint it follows.
        coefficients: Polynomial coefficients, constant term first (1 to 8 of them, finite).
    """

    joint: int
    source: int
    coefficients: tuple[float, ...]

    def value(self, source_angle: FloatArray) -> FloatArray:
        """The driven joint's angle [rad] for source angles (...,) [rad] (Horner's scheme)."""
        out = np.zeros_like(np.asarray(source_angle, dtype=float))
        for c in reversed(self.coefficients):
            out = out * source_angle + c
        return np.asarray(out)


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
        up: Swivel-angle reference direction in the world frame (unit vector; see ``swivel_angle``).
        coupled_limits: Limits on linear combinations of joints (``swivel.kinematics.model.CoupledLimit``).
        couplings: Coupled joints (:class:`Coupling`), at most one per driven joint.
        wrist_region: A region of the wrist's tilt (``swivel.kinematics.model.WristRegion``) besides the boxes.
    """

    name: str
    joint_names: tuple[str, ...]
    fixed: FloatArray
    axes: FloatArray
    offsets: FloatArray
    lower: FloatArray
    upper: FloatArray
    velocity: FloatArray
    up: FloatArray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    coupled_limits: tuple[CoupledLimit, ...] = ()
    couplings: tuple[Coupling, ...] = ()
    wrist_region: WristRegion | None = None

    def __post_init__(self) -> None:
        self._validate_shapes()
        _validate_couplings(self)
        up = np.asarray(self.up, dtype=float)
        if up.shape != (3,) or not np.all(np.isfinite(up)) or np.linalg.norm(up) < 1e-12:
            raise InvalidModelError(f"up must be a finite non-zero 3-vector, got {up.tolist()}")
        norm = float(np.linalg.norm(up))
        object.__setattr__(self, "up", up if norm == 1.0 else up / norm)

    def _validate_shapes(self) -> None:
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

    @cached_property
    def z_form(self) -> FloatArray:
        """The same chain with every joint axis on +z: ``G_0 Rz(t_1) G_1 ... Rz(t_n) G_n``, shape (n+1, 4, 4),
        ``G_{i-1} = F_{i-1} A_i`` and ``G_i = A_i^T F_i ...`` with ``A_i`` a rotation taking +z to ``a_i``
        (since ``R(a, t) = A Rz(t) A^T``). ``fixed`` itself when every axis is already +z (DH chains)."""
        frames = axis_frames(self.axes)
        if frames is None:
            return self.fixed
        out = np.array(self.fixed)
        for i in range(self.dof):
            out[i, :, :3] = out[i, :, :3] @ frames[i]
            out[i + 1, :3, :] = frames[i].T @ out[i + 1, :3, :]
        return out

    @cached_property
    def srs(self) -> SRSGeometry | None:
        """The SRS geometry detected from the axes (closed form and swivel angle), or None (see :attr:`srs_problem`)."""
        from swivel.kinematics.srs import srs_geometry

        return srs_geometry(self)[0]

    @cached_property
    def srs_problem(self) -> str | None:
        """Why the chain is not SRS (None if it is)."""
        from swivel.kinematics.srs import srs_geometry

        return srs_geometry(self)[1]

    @cached_property
    def points(self) -> ChainPoints | None:
        """Where the shoulder, elbow and wrist points sit in the chain (7-joint chains; None otherwise)."""
        from swivel.kinematics.srs import chain_points

        return chain_points(self) if self.dof == 7 else None

    def driven(self, q: FloatArray) -> FloatArray:
        """``q`` (..., n) [rad] with every coupled joint's entry replaced by its coupling (``q`` itself if none)."""
        if not self.couplings:
            return q
        out = np.array(q, dtype=float)
        for coupling in self.couplings:
            out[..., coupling.joint] = coupling.value(out[..., coupling.source])
        return out

    def centre(self) -> FloatArray:
        """Middle of each joint's limits [rad] (0 for unlimited joints), shape (n,)."""
        finite = np.isfinite(self.lower) & np.isfinite(self.upper)
        return np.where(finite, 0.5 * (np.where(finite, self.lower, 0) + np.where(finite, self.upper, 0)), 0.0)

    def sample_bounds(self) -> tuple[FloatArray, FloatArray]:
        """Limits with unlimited sides replaced by +-pi [rad] (for random starts)."""
        low = np.where(np.isfinite(self.lower), self.lower, -np.pi)
        return low, np.where(np.isfinite(self.upper), self.upper, np.pi)


def _validate_couplings(chain: Chain) -> None:
    driven = [c.joint for c in chain.couplings]
    if len(set(driven)) != len(driven):
        raise InvalidModelError(f"a joint can follow one coupling only, got driven joints {driven}")
    for coupling in chain.couplings:
        label = f"coupling of joint {coupling.joint + 1}"
        if not all(0 <= j < chain.dof for j in (coupling.joint, coupling.source)):
            raise InvalidModelError(f"{label}: joint and source must be 0-based indices below {chain.dof}")
        if coupling.joint == coupling.source or coupling.source in driven:
            raise InvalidModelError(f"{label}: the source (joint {coupling.source + 1}) must be a free joint")
        coefficients = np.asarray(coupling.coefficients, dtype=float)
        if not 1 <= coefficients.size <= 8 or not np.all(np.isfinite(coefficients)):
            raise InvalidModelError(f"{label}: needs 1 to 8 finite coefficients, got {list(coupling.coefficients)}")
        if np.any(np.abs(coefficients) > MAX_ANGLE):
            raise InvalidModelError(f"{label}: coefficients must not exceed {MAX_ANGLE:g} in size")


def require_uncoupled(chain: Chain, solver: str) -> None:
    """InvalidModelError if ``chain`` has coupled joints, which ``solver`` does not support (yet)."""
    if chain.couplings:
        joints = ", ".join(str(c.joint + 1) for c in chain.couplings)
        raise InvalidModelError(
            f"chain {chain.name!r} has coupled joints ({joints}); the {solver} solver does not support coupled joints"
        )


def axis_frames(axes: FloatArray) -> FloatArray | None:
    """Rotations ``A_i`` (n, 3, 3) taking +z to each unit axis ``a_i`` (the shortest rotation; a half turn about
    +x for -z), or None when every axis is exactly +z."""
    z = np.array([0.0, 0.0, 1.0])
    if np.all(axes == z):
        return None
    out = np.empty((axes.shape[0], 3, 3))
    for i, axis in enumerate(axes):
        cross = np.cross(z, axis)
        sine, cosine = float(np.linalg.norm(cross)), float(axis @ z)
        if sine < 1e-12:
            out[i] = np.eye(3) if cosine > 0 else np.diag([1.0, -1.0, -1.0])
            continue
        x, y, w = cross / sine
        out[i] = np.reshape(axis_rotation_entries(x, y, w, cosine, sine), (3, 3))
    return out


def as_chain(model: ArmModel | Chain) -> Chain:
    """The chain of a model: ``model`` itself, or a DH model's ``model.chain``."""
    return model if isinstance(model, Chain) else model.chain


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
    compiled kernels (``swivel.kinematics.kernels.chain_pose`` on any chain's :attr:`Chain.z_form`, the Newton
    kernel) and the CasADi graph (``swivel.solvers.numeric.casadi_chain``) are tested against it
    (``tests/test_fk_forms.py``). Coupled joints follow their couplings."""
    q = chain.driven(q)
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
    q = chain.driven(q)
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
        up=model.up,
        coupled_limits=model.coupled_limits,
        wrist_region=model.wrist_region,
    )
