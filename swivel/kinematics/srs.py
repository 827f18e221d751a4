"""Geometry derived once per chain (``swivel.kinematics.chain.Chain``) from its joint axes, whatever described
it (DH rows or URDF): the shoulder, elbow and wrist points of a 7-joint chain and, for SRS chains, the
constants of the closed-form solver. Everything is computed on the chain's ``z_form`` (every axis on +z).

An SRS chain has joint axes 1-3 meeting in one point (the shoulder S) and axes 5-7 meeting in one point (the
wrist W). The elbow point E is the foot of the perpendicular from S to joint axis 4. For such a chain the
distance |SW| depends on theta_4 only: ``|SW|^2 = A + B cos t4 + C sin t4`` (t4 = theta_4 + offset).

For any chain (SRS or not) the reported points are fixed in a link: S in link 2, E in link 4, W in link 6,
placed by least squares on the axes at q = 0, so that FK reports points for every model.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from swivel.kinematics.rotations import FloatArray
from swivel.kinematics.swivel_angle import fallback_reference

if TYPE_CHECKING:
    from swivel.kinematics.chain import Chain

#: Relative tolerance (to the chain's size) for axes meeting and for non-degenerate geometry.
RELATIVE_TOLERANCE = 1e-9


@dataclass(frozen=True)
class TripleConstants:
    """Constants of three consecutive intersecting revolute axes: ``R = P0 Rz(t1) P1 Rz(t2) P2 Rz(t3)``.

    ``w`` is axis 1 and ``v`` axis 3 in the frame of axis 2; the middle angle obeys
    ``w . Rz(t2) v = e_z . (P0^T R e_z)``, i.e. ``rho cos(t2 - base) + delta = target``.
    """

    p0: FloatArray
    p1: FloatArray
    p2: FloatArray
    rho: float
    base: float
    delta: float
    branch_sign: float  # +1 if the '+acos' root gives sin(theta_middle) >= 0, else -1


@dataclass(frozen=True)
class ChainPoints:
    """Where the four reported points sit: shoulder in joint frame 2, elbow in 4, wrist in 6 (local coords)."""

    shoulder_in_j2: FloatArray
    elbow_in_j4: FloatArray
    wrist_in_j6: FloatArray
    fallback: FloatArray  # swivel reference used when SW is parallel to up (world)


@dataclass(frozen=True)
class SRSGeometry:
    """Constants of the closed-form IK of an SRS chain (all positions in m), a value the chain carries
    (``chain.srs``): S, E, W in its frames, the segment lengths ``upper_arm`` and ``forearm``, the swivel
    reference ``up`` and its fallback, and the z-form transforms ``fused`` the constants refer to."""

    shoulder: FloatArray  # S in the world
    shoulder_in_j3: FloatArray
    elbow_in_j3: FloatArray  # E in joint frame 3
    axis4_in_j3: FloatArray  # unit direction of joint axis 4 in joint frame 3
    wrist_in_j4: FloatArray  # W in joint frame 4
    wrist_in_j7: FloatArray  # W in joint frame 7
    upper_arm: float  # |SE|
    forearm: float  # |EW|
    reach_a: float  # |SW|^2 = A + B cos t4 + C sin t4
    reach_b: float
    reach_c: float
    elbow_branch_sign: float
    elbow_normal_sign: float  # sign linking the SEW-plane normal to axis 4 on the +elbow branch
    shoulder_triple: TripleConstants
    wrist_triple: TripleConstants
    f3: FloatArray  # fused transform between joint frames 3 and 4 (before Rz(t4))
    f7_inverse: FloatArray  # inverse of the last fused transform (hand -> joint frame 7)
    fused: FloatArray  # the chain's z-form transforms G_0..G_7 (shape (8, 4, 4))
    offsets: FloatArray  # joint offsets [rad], shape (7,)
    up: FloatArray  # swivel reference direction (world, unit)
    fallback: FloatArray  # reference used when SW is parallel to up (world, unit)

    @property
    def reach_rho(self) -> float:
        return float(np.hypot(self.reach_b, self.reach_c))

    @property
    def reach_base(self) -> float:
        return float(np.arctan2(self.reach_c, self.reach_b))

    @property
    def max_reach(self) -> float:
        """Largest |SW| [m]."""
        return float(np.sqrt(max(self.reach_a + self.reach_rho, 0.0)))

    @property
    def min_reach(self) -> float:
        """Smallest |SW| [m]."""
        return float(np.sqrt(max(self.reach_a - self.reach_rho, 0.0)))


def _nearest_point(origins: FloatArray, directions: FloatArray) -> tuple[FloatArray, float]:
    """Least-squares point nearest to lines (origin, unit direction) and its largest distance to them."""
    projector_sum = np.zeros((3, 3))
    rhs = np.zeros(3)
    for origin, direction in zip(origins, directions, strict=True):
        projector = np.eye(3) - np.outer(direction, direction)
        projector_sum += projector
        rhs += projector @ origin
    point = np.asarray(np.linalg.lstsq(projector_sum, rhs, rcond=None)[0], dtype=np.float64)
    distances = [
        np.linalg.norm((np.eye(3) - np.outer(d, d)) @ (point - o)) for o, d in zip(origins, directions, strict=True)
    ]
    return point, float(max(distances))


def _chain_scale(chain: Chain) -> float:
    """Length scale [m] of the chain: the summed link offsets after the base (tolerances are relative to it)."""
    return max(float(np.abs(chain.z_form[1:, :3, 3]).sum()), 1e-3)


def frames_at_zero(chain: Chain) -> FloatArray:
    """Joint frames (n, 4, 4) of the z-form at q = 0 (z: each joint's axis), by numpy products."""
    fused, offsets = chain.z_form, chain.offsets
    frames = np.empty((chain.dof, 4, 4))
    transform = fused[0]
    for i in range(chain.dof):
        c, s = np.cos(offsets[i]), np.sin(offsets[i])
        rz = np.array([[c, -s, 0.0, 0.0], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
        frames[i] = transform @ rz
        transform = frames[i] @ fused[i + 1]
    return frames


def _inverse(transform: FloatArray) -> FloatArray:
    inverse = np.eye(4)
    inverse[:3, :3] = transform[:3, :3].T
    inverse[:3, 3] = -transform[:3, :3].T @ transform[:3, 3]
    return inverse


def _to_local(frame: FloatArray, point: FloatArray) -> FloatArray:
    return np.asarray(frame[:3, :3].T @ (point - frame[:3, 3]))


def _branch_sign(base: float, offset: float) -> float:
    return 1.0 if np.cos(base - offset) >= 0 else -1.0


def chain_points(chain: Chain) -> ChainPoints:
    """Reported-point placement for any 7-joint chain (see module docstring), in the z-form's joint frames."""
    frames = frames_at_zero(chain)
    origins, axes = frames[:, :3, 3], frames[:, :3, 2]
    shoulder, _ = _nearest_point(origins[0:3], axes[0:3])
    wrist, _ = _nearest_point(origins[4:7], axes[4:7])
    elbow = origins[3] + ((shoulder - origins[3]) @ axes[3]) * axes[3]
    return ChainPoints(
        shoulder_in_j2=_to_local(frames[1], shoulder),
        elbow_in_j4=_to_local(frames[3], elbow),
        wrist_in_j6=_to_local(frames[5], wrist),
        fallback=fallback_reference(chain.up),
    )


def _triple(chain: Chain, first: int, fused: FloatArray, tol: float) -> TripleConstants | str:
    """Constants of joints first..first+2 (0-based), or the reason they are not a spherical triple."""
    p0 = fused[first][:3, :3]
    p1 = fused[first + 1][:3, :3]
    p2 = fused[first + 2][:3, :3]
    v = p2[:, 2]
    w = p1.T[:, 2]
    alpha = w[0] * v[0] + w[1] * v[1]
    beta = w[1] * v[0] - w[0] * v[1]
    rho = float(np.hypot(alpha, beta))
    if rho < tol:
        return f"joint axis {first + 2} is parallel to axis {first + 1} or {first + 3}"
    base = float(np.arctan2(beta, alpha))
    return TripleConstants(
        p0=p0,
        p1=p1,
        p2=p2,
        rho=rho,
        base=base,
        delta=float(w[2] * v[2]),
        branch_sign=_branch_sign(base, float(chain.offsets[first + 1])),
    )


def srs_geometry(chain: Chain) -> tuple[SRSGeometry | None, str | None]:
    """SRS constants of ``chain``, or ``(None, reason)`` if the chain is not SRS."""
    if chain.dof != 7:
        return None, f"an SRS chain has 7 joints, this one has {chain.dof}"
    if chain.couplings:
        return None, "the chain has coupled joints"
    scale = _chain_scale(chain)
    tol = RELATIVE_TOLERANCE * scale
    frames = frames_at_zero(chain)
    origins, axes = frames[:, :3, 3], frames[:, :3, 2]
    shoulder, shoulder_miss = _nearest_point(origins[0:3], axes[0:3])
    if shoulder_miss > tol:
        return None, (f"shoulder axes 1-3 do not meet in a point (closest approach {shoulder_miss:.3g} m)")
    wrist, wrist_miss = _nearest_point(origins[4:7], axes[4:7])
    if wrist_miss > tol:
        return None, f"wrist axes 5-7 do not meet in a point (closest approach {wrist_miss:.3g} m)"
    fused = chain.z_form
    shoulder_triple = _triple(chain, 0, fused, RELATIVE_TOLERANCE)
    wrist_triple = _triple(chain, 4, fused, RELATIVE_TOLERANCE)
    for triple in (shoulder_triple, wrist_triple):
        if isinstance(triple, str):
            return None, triple
    assert isinstance(shoulder_triple, TripleConstants) and isinstance(wrist_triple, TripleConstants)

    shoulder_in_j3 = _to_local(frames[2], shoulder)
    wrist_in_j4 = _to_local(frames[3], wrist)
    f3 = fused[3]
    axis4_origin, axis4 = f3[:3, 3], f3[:3, 2]
    elbow_in_j3 = axis4_origin + ((shoulder_in_j3 - axis4_origin) @ axis4) * axis4
    upper_arm = float(np.linalg.norm(elbow_in_j3 - shoulder_in_j3))
    elbow_in_j4 = f3[:3, :3].T @ (elbow_in_j3 - axis4_origin)
    forearm = float(np.linalg.norm(wrist_in_j4 - elbow_in_j4))
    if upper_arm < tol or forearm < tol:
        return None, "the elbow axis passes through the shoulder or the wrist point"

    # |SW|^2 = |Rz(t4) w4 + z|^2 with z = R_F3^T (p_F3 - s3).
    z = f3[:3, :3].T @ (axis4_origin - shoulder_in_j3)
    w4 = wrist_in_j4
    reach_a = float(w4 @ w4 + z @ z + 2 * z[2] * w4[2])
    reach_b = float(2 * (z[0] * w4[0] + z[1] * w4[1]))
    reach_c = float(2 * (z[1] * w4[0] - z[0] * w4[1]))
    if np.hypot(reach_b, reach_c) < tol * scale:
        return None, "the elbow joint does not change the shoulder-wrist distance"
    reach_base = float(np.arctan2(reach_c, reach_b))
    elbow_branch_sign = _branch_sign(reach_base, float(chain.offsets[3]))

    # Orientation of the SEW plane normal relative to axis 4 on the +elbow branch (used when SEW is flat).
    t4 = reach_base + elbow_branch_sign * 0.5
    rz = np.array([[np.cos(t4), -np.sin(t4), 0.0], [np.sin(t4), np.cos(t4), 0.0], [0.0, 0.0, 1.0]])
    b = axis4_origin + f3[:3, :3] @ (rz @ w4) - shoulder_in_j3
    a = elbow_in_j3 - shoulder_in_j3
    elbow_normal_sign = 1.0 if np.cross(b, a) @ axis4 >= 0 else -1.0

    geometry = SRSGeometry(
        shoulder=shoulder,
        shoulder_in_j3=shoulder_in_j3,
        elbow_in_j3=elbow_in_j3,
        axis4_in_j3=axis4,
        wrist_in_j4=wrist_in_j4,
        wrist_in_j7=_to_local(frames[6], wrist),
        upper_arm=upper_arm,
        forearm=forearm,
        reach_a=reach_a,
        reach_b=reach_b,
        reach_c=reach_c,
        elbow_branch_sign=elbow_branch_sign,
        elbow_normal_sign=elbow_normal_sign,
        shoulder_triple=shoulder_triple,
        wrist_triple=wrist_triple,
        f3=f3,
        f7_inverse=_inverse(fused[7]),
        fused=fused,
        offsets=chain.offsets,
        up=chain.up,
        fallback=fallback_reference(chain.up),
    )
    return geometry, None
