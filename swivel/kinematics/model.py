"""Arm models: a serial chain of revolute joints described by Denavit-Hartenberg rows.

Two DH conventions are accepted (angles in rad, lengths in m):

* ``modified`` (Craig; the seed thesis): row i holds a_{i-1}, alpha_{i-1}, d_i, theta_offset_i and
  ``T_{i-1,i} = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i + offset_i) Tz(d_i)``.
* ``standard``: row i holds a_i, alpha_i, d_i, theta_offset_i and
  ``T_{i-1,i} = Rz(theta_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``.

The hand pose is ``transform_hand_to_world = base @ T_01 ... T_67 @ tool``. Internally both conventions are
fused into ``F_0 Rz(t_1) F_1 Rz(t_2) ... Rz(t_7) F_7`` with constant transforms ``F_i``; the frame just after
``Rz(t_i)`` (a "joint frame") has joint i's axis as its z axis through its origin and moves with link i.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Literal

import numpy as np

from swivel.errors import InvalidInputError, InvalidModelError
from swivel.kinematics.angles import half_ranges
from swivel.kinematics.pose import pose_from_matrix
from swivel.kinematics.rotations import FloatArray, homogeneous, rot_x

if TYPE_CHECKING:
    from swivel.kinematics.chain import Chain
    from swivel.kinematics.srs import ChainPoints, SRSGeometry

DHConvention = Literal["modified", "standard"]

#: Axes closer than this [m] count as meeting in a point (SRS check).
AXIS_MEET_TOLERANCE = 1e-9
#: Largest DH length |a|, |d| [m]: far beyond any arm's link, and it keeps FK finite.
MAX_LENGTH = 1000.0
#: Largest |angle| [rad] of a DH twist or offset, a finite joint limit, or a reference angle: ~160 turns, far
#: beyond any joint, and it keeps sums, squares and normalised margins finite.
MAX_ANGLE = 1000.0


@dataclass(frozen=True)
class Joint:
    """One revolute joint: its DH row, its name and its limits.

    Attributes:
        name: Joint name, e.g. ``elbow_flexion``.
        a: DH link length [m] (a_{i-1} in the modified convention, a_i in the standard one).
        alpha: DH link twist [rad] (alpha_{i-1} or alpha_i likewise).
        d: DH link offset [m].
        theta_offset: Constant added to the joint variable [rad].
        lower: Lower position limit [rad] (-inf allowed).
        upper: Upper position limit [rad] (+inf allowed).
        velocity: Optional velocity limit [rad/s].
    """

    name: str
    a: float
    alpha: float
    d: float
    theta_offset: float = 0.0
    lower: float = -np.inf
    upper: float = np.inf
    velocity: float | None = None


@dataclass(frozen=True)
class CoupledLimit:
    """A limit on a linear combination of joints: ``lower <= sum_j coefficients[j] * q_j <= upper`` [rad].

    The combination is an angle: it is compared modulo 2 pi, wrapped into ``[lower, lower + 2 pi)``. Example:
    the human arms' humeral axial rotation ``q1 + q3`` (plane of elevation plus ISB axial rotation).

    Attributes:
        name: What the combination is, e.g. ``humeral_rotation``.
        coefficients: One per joint (7); the closed-form solvers take +-1 on the two outer joints of one
            spherical triple (see ``swivel.solvers.coupled``).
        lower, upper: Bounds [rad], less than a turn apart.
    """

    name: str
    coefficients: tuple[float, ...]
    lower: float
    upper: float

    def value(self, q: FloatArray) -> FloatArray:
        """The combination of configurations ``q`` (..., 7) [rad], wrapped into [lower, lower + 2 pi)."""
        raw = np.asarray(q, dtype=float) @ np.asarray(self.coefficients, dtype=float)
        return np.asarray(self.lower + np.mod(raw - self.lower, 2.0 * np.pi))

    @property
    def half(self) -> float:
        """Half the range [rad] (normalises the margin)."""
        return float(half_ranges(np.array(self.lower), np.array(self.upper)))


@dataclass(frozen=True)
class WristRegion:
    """A limit on the wrist's tilt: a region of the forearm's long axis seen from the hand (joints 6 and 7).

    ``v``, the axis of joint 5 (the forearm's long axis) in the frame of joint 7, depends on q6 and q7 only. In
    the region frame (z: v at q6 = q7 = 0; x: where +q6 tilts it; y: where +q7 tilts it) the region is four
    quarter-ellipse cones: in the quadrant (sign v_x, sign v_y), inside means
    ``(v_x / tan F)^2 + (v_y / tan D)^2 <= v_z^2`` and ``v_z > 0``, with F the q6 bound and D the q7 bound of
    that side. On the axes it is the box [flexion_lower, flexion_upper] x [deviation_lower, deviation_upper];
    off them it is smaller (combined flexion and deviation). The exact solver and the margin:
    ``swivel.solvers.wrist``.

    Attributes:
        name: e.g. ``wrist_region``.
        flexion_lower, flexion_upper: Bounds of q6 on its axis [rad], in (-pi/2, 0) and (0, pi/2).
        deviation_lower, deviation_upper: Bounds of q7 on its axis [rad], likewise.
    """

    name: str
    flexion_lower: float
    flexion_upper: float
    deviation_lower: float
    deviation_upper: float

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(flexion_lower, flexion_upper, deviation_lower, deviation_upper) [rad]."""
        return (self.flexion_lower, self.flexion_upper, self.deviation_lower, self.deviation_upper)


@dataclass(frozen=True, eq=False)
class ArmModel:
    """A serial revolute chain, validated on construction.

    Attributes:
        name: Human-readable name.
        dh_convention: ``"modified"`` or ``"standard"``.
        joints: The joints, proximal first.
        base: ``transform_chain_base_to_world`` (4x4); the world frame is the one poses are given in.
        tool: ``transform_hand_to_last_joint_frame`` (4x4): the hand/tool frame in the last DH frame.
        up: Swivel-angle reference direction in the world frame (unit vector).
        id: Built-in id, if the model came from one.
        description: Free text.
        coupled_limits: Limits on linear combinations of joints (:class:`CoupledLimit`), besides the boxes.
        wrist_region: A region of the wrist's tilt (:class:`WristRegion`) besides the boxes of joints 6 and 7.
    """

    name: str
    dh_convention: DHConvention
    joints: tuple[Joint, ...]
    base: FloatArray = field(default_factory=lambda: np.eye(4))
    tool: FloatArray = field(default_factory=lambda: np.eye(4))
    up: FloatArray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    id: str | None = None
    description: str = ""
    coupled_limits: tuple[CoupledLimit, ...] = ()
    wrist_region: WristRegion | None = None

    def __post_init__(self) -> None:
        _validate(self)
        object.__setattr__(self, "base", pose_from_matrix(self.base, "base"))
        object.__setattr__(self, "tool", pose_from_matrix(self.tool, "tool"))
        up = np.array(self.up, dtype=float)
        object.__setattr__(self, "up", up / np.linalg.norm(up))

    # ----------------------------------------------------------------------------------- derived data
    @property
    def dof(self) -> int:
        """Number of joints."""
        return len(self.joints)

    @property
    def joint_names(self) -> list[str]:
        return [j.name for j in self.joints]

    @cached_property
    def lower(self) -> FloatArray:
        """Lower position limits [rad], shape (dof,)."""
        return np.array([j.lower for j in self.joints])

    @cached_property
    def upper(self) -> FloatArray:
        """Upper position limits [rad], shape (dof,)."""
        return np.array([j.upper for j in self.joints])

    @cached_property
    def theta_offsets(self) -> FloatArray:
        return np.array([j.theta_offset for j in self.joints])

    @cached_property
    def fused_transforms(self) -> FloatArray:
        """The constant transforms F_0..F_n (shape (dof+1, 4, 4)) of ``F_0 Rz(t_1) F_1 ... Rz(t_n) F_n``."""
        pre: list[FloatArray] = []
        post: list[FloatArray] = []
        for joint in self.joints:
            if self.dh_convention == "modified":
                pre.append(homogeneous(rot_x(joint.alpha), np.array([joint.a, 0.0, 0.0])))
                post.append(homogeneous(translation=np.array([0.0, 0.0, joint.d])))
            else:
                pre.append(np.eye(4))
                post.append(
                    homogeneous(translation=np.array([0.0, 0.0, joint.d]))
                    @ homogeneous(rot_x(joint.alpha), np.array([joint.a, 0.0, 0.0]))
                )
        fused = [self.base @ pre[0]]
        fused += [post[i] @ pre[i + 1] for i in range(self.dof - 1)]
        fused.append(post[-1] @ self.tool)
        return np.stack(fused)

    def joint_frames_at(self, q: FloatArray) -> FloatArray:
        """Joint frames J_1..J_n in the world for one configuration ``q`` [rad], shape (dof, 4, 4)."""
        from swivel.kinematics.kernels import forward_kinematics_batch

        pose = np.empty((1, 4, 4))
        frames = np.empty((1, self.dof, 4, 4))
        rows = np.arange(self.dof, dtype=np.int64)
        q = np.ascontiguousarray(np.asarray(q, dtype=float).reshape(1, self.dof))
        forward_kinematics_batch(q, self.fused_transforms, self.theta_offsets, rows, pose, frames)
        return np.asarray(frames[0])

    @cached_property
    def chain(self) -> Chain:
        """This model as a general chain (``swivel.kinematics.chain``), built once per model object."""
        from swivel.kinematics.chain import chain_of

        return chain_of(self)

    @property
    def points(self) -> ChainPoints:
        """Where the reported shoulder, elbow and wrist points sit: those of :attr:`chain` (7 joints)."""
        points = self.chain.points
        assert points is not None
        return points

    @property
    def srs(self) -> SRSGeometry | None:
        """The SRS geometry detected from :attr:`chain`'s axes, or None if it is not SRS (see ``srs_problem``)."""
        return self.chain.srs

    @property
    def srs_problem(self) -> str | None:
        """Why the chain is not SRS (None if it is)."""
        return self.chain.srs_problem

    def within_limits(self, q: FloatArray, tolerance: float = 0.0) -> np.ndarray:
        """Boolean mask (...,) of configurations inside every position and coupled limit (``tolerance`` [rad])."""
        q = np.asarray(q, dtype=float)
        inside = np.all((q >= self.lower - tolerance) & (q <= self.upper + tolerance), axis=-1)
        for limit in self.coupled_limits:
            inside &= coupled_inside(limit, q, tolerance)
        if self.wrist_region is not None:
            from swivel.kinematics.wrist_region import region_inside

            inside &= region_inside(self, q, tolerance)
        return np.asarray(inside)


def coupled_inside(limit: CoupledLimit, q: FloatArray, tolerance: float = 0.0) -> np.ndarray:
    """Whether configurations ``q`` (..., 7) satisfy ``limit`` (within ``tolerance`` [rad] at both ends)."""
    raw = np.asarray(q, dtype=float) @ np.asarray(limit.coefficients, dtype=float)
    shifted = np.mod(raw - (limit.lower - tolerance), 2.0 * np.pi)
    return np.asarray(shifted <= limit.upper - limit.lower + 2.0 * tolerance)


def _validate(model: ArmModel) -> None:
    """Raise InvalidModelError with a precise message if ``model`` is malformed."""
    if model.dh_convention not in ("modified", "standard"):
        raise InvalidModelError(f"dh_convention must be 'modified' or 'standard', got {model.dh_convention!r}")
    if len(model.joints) != 7:
        raise InvalidModelError(f"a model needs exactly 7 joints, got {len(model.joints)}")
    names = [j.name for j in model.joints]
    if len(set(names)) != len(names) or any(not n for n in names):
        raise InvalidModelError(f"joint names must be non-empty and distinct, got {names}")
    for index, joint in enumerate(model.joints, start=1):
        for attr, bound, unit in (
            ("a", MAX_LENGTH, "m"),
            ("alpha", MAX_ANGLE, "rad"),
            ("d", MAX_LENGTH, "m"),
            ("theta_offset", MAX_ANGLE, "rad"),
        ):
            value = abs(getattr(joint, attr))
            if not np.isfinite(value):
                raise InvalidModelError(f"joint {index} ({joint.name}): {attr} must be finite")
            if value > bound:
                raise InvalidModelError(
                    f"joint {index} ({joint.name}): |{attr}| = {value:.6g} {unit} exceeds {bound:g} {unit}"
                )
        for limit in (joint.lower, joint.upper):
            if np.isfinite(limit) and abs(limit) > MAX_ANGLE:
                raise InvalidModelError(
                    f"joint {index} ({joint.name}): limit {limit:.6g} rad exceeds {MAX_ANGLE:g} in size "
                    "(leave it out for an unlimited joint)"
                )
        if np.isnan(joint.lower) or np.isnan(joint.upper):
            raise InvalidModelError(f"joint {index} ({joint.name}): limits must not be NaN")
        if not joint.lower <= joint.upper:
            raise InvalidModelError(
                f"joint {index} ({joint.name}): lower limit {joint.lower} exceeds upper limit "
                f"{joint.upper}: the limits admit nothing"
            )
        if joint.velocity is not None and not (np.isfinite(joint.velocity) and joint.velocity > 0):
            raise InvalidModelError(f"joint {index} ({joint.name}): velocity limit must be positive and finite")
    for label in ("base", "tool"):
        try:
            pose_from_matrix(getattr(model, label), label)  # offsets up to MAX_POSITION: site or map frames
        except InvalidInputError as exc:
            raise InvalidModelError(str(exc)) from exc
    _validate_coupled(model)
    _validate_region(model)
    up = np.asarray(model.up, dtype=float)
    if up.shape != (3,) or not np.all(np.isfinite(up)) or np.linalg.norm(up) < 1e-12:
        raise InvalidModelError(f"up must be a finite non-zero 3-vector, got {up.tolist()}")


def _validate_coupled(model: ArmModel) -> None:
    names = [c.name for c in model.coupled_limits]
    if len(set(names)) != len(names) or any(not n for n in names):
        raise InvalidModelError(f"coupled limit names must be non-empty and distinct, got {names}")
    for limit in model.coupled_limits:
        label = f"coupled limit {limit.name!r}"
        coefficients = np.asarray(limit.coefficients, dtype=float)
        if coefficients.shape != (len(model.joints),) or not np.all(np.isfinite(coefficients)):
            raise InvalidModelError(f"{label}: needs {len(model.joints)} finite coefficients, got {list(coefficients)}")
        if not np.any(coefficients):
            raise InvalidModelError(f"{label}: the coefficients are all zero")
        if not (
            np.isfinite(limit.lower)
            and np.isfinite(limit.upper)
            and max(abs(limit.lower), abs(limit.upper)) <= MAX_ANGLE
        ):
            raise InvalidModelError(f"{label}: bounds must be finite and at most {MAX_ANGLE:g} rad in size")
        if not 0.0 <= limit.upper - limit.lower < 2.0 * np.pi:
            raise InvalidModelError(
                f"{label}: needs lower <= upper less than a turn apart (the combination is an angle), "
                f"got [{limit.lower:.6g}, {limit.upper:.6g}] rad"
            )
        for j in np.flatnonzero(coefficients):
            joint = model.joints[j]
            if not (np.isfinite(joint.lower) and np.isfinite(joint.upper) and joint.upper - joint.lower <= 2 * np.pi):
                raise InvalidModelError(
                    f"{label}: joint {j + 1} ({joint.name}) needs finite limits at most a turn apart (they fix "
                    "which value of the angle the combination adds); give an inline model without the coupled limit "
                    "for wider joint limits"
                )


def _validate_region(model: ArmModel) -> None:
    region = model.wrist_region
    if region is None:
        return
    label = f"wrist region {region.name!r}"
    if not region.name or region.name in {c.name for c in model.coupled_limits}:
        raise InvalidModelError(f"{label}: needs a non-empty name distinct from the coupled limits' names")
    for attr in ("flexion_lower", "deviation_lower"):
        if not -np.pi / 2 < getattr(region, attr) < 0.0:
            raise InvalidModelError(f"{label}: {attr} must lie in (-pi/2, 0) rad, got {getattr(region, attr)!r}")
    for attr in ("flexion_upper", "deviation_upper"):
        if not 0.0 < getattr(region, attr) < np.pi / 2:
            raise InvalidModelError(f"{label}: {attr} must lie in (0, pi/2) rad, got {getattr(region, attr)!r}")
