"""Closed-form inverse kinematics of SRS arms at a given swivel angle (seed 004, corrected).

Pipeline for a hand pose T and swivel angle phi (compiled loop over N poses in ``closed_form_kernel``):

1. Wrist point W from T (for the human arm this is ``W = p - l3 a``, digest section 3.1: no angle-axis detour).
2. Elbow angle from ``|SW|^2 = A + B cos t4 + C sin t4``: two roots, the elbow branches.
3. The elbow direction at phi (digest section 2.8) fixes the orientation of joint frame 3: it maps the
   local shoulder->wrist and shoulder->elbow directions onto the world ones.
4. Shoulder angles from that orientation, wrist angles from ``R_J4^T R_J7`` (each two roots: the shoulder and
   wrist branches), with atan2 throughout (digest section 7, item 25: theta7 by atan2, not acos).

Degenerate configurations are solved, never NaN, and flagged: at a gimbal (middle joint of a triple at
its singular value) the two coupled joints share the coupled rotation so that both sit equally deep
inside their limits; for a straight arm the swivel frame still orients the elbow axis.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Protocol

import numpy as np

from swivel.errors import InvalidInputError, NotSRSError, UnreachableError
from swivel.kinematics.angles import LIMIT_TOLERANCE, half_ranges, limit_centres, wrap_to_pi
from swivel.kinematics.chain import Chain, as_chain
from swivel.kinematics.model import ArmModel, coupled_inside
from swivel.kinematics.rotations import FloatArray
from swivel.kinematics.srs import SRSGeometry
from swivel.kinematics.swivel_angle import MIN_SHOULDER_WRIST, PARALLEL_TOLERANCE, STRAIGHT_ARM_TOLERANCE
from swivel.solvers.closed_form_kernel import solve_batch

#: Branch labels (shoulder, elbow, wrist), in the order solutions are returned; the thesis branch first.
BRANCHES: tuple[tuple[int, int, int], ...] = tuple((s, e, w) for s in (1, -1) for e in (1, -1) for w in (1, -1))
#: A wrist point this far [m] outside the reachable shell is still solved on the shell (round-off).
REACH_TOLERANCE = 1e-9
#: |sin| of the angle between the outer axes of a triple below which it counts as a gimbal (round-off level:
#: just above it the generic formulas still reproduce the rotation exactly).
GIMBAL_TOLERANCE = 1e-14


@dataclass(frozen=True)
class ClosedFormIK:
    """All eight branch solutions for N poses at given swivel angles.

    Attributes:
        q: Joint values [rad], shape (N, 8, 7), branches in :data:`BRANCHES` order.
        within_limits: Shape (N, 8).
        position_error: |p_FK - p_target| [m], shape (N, 8).
        orientation_error: Angle of R_FK^T R_target [rad], shape (N, 8).
        reachable: Shape (N,). Unreachable poses are solved for the nearest wrist point on the reachable
            shell (the arm stretched or folded toward the target), so their residuals say how far off they are.
        reach_excess: How far [m] the wrist point lies outside the reachable shell (0 if inside), (N,).
        shoulder_singular, wrist_singular: Gimbal flags, shape (N, 8).
        elbow_singular: Straight (or fully folded) arm, shape (N,).
        phi_fallback: The shoulder-wrist line is parallel to ``up``: phi is measured from the fallback
            reference, shape (N,).
        phi: The swivel angles solved for [rad], shape (N,).
    """

    q: FloatArray
    within_limits: np.ndarray
    position_error: FloatArray
    orientation_error: FloatArray
    reachable: np.ndarray
    reach_excess: FloatArray
    shoulder_singular: np.ndarray
    elbow_singular: np.ndarray
    wrist_singular: np.ndarray
    phi_fallback: np.ndarray
    phi: FloatArray


def require_srs(model: ArmModel | Chain) -> SRSGeometry:
    """The model's SRS geometry (detected from its chain), or NotSRSError saying why the closed form does not apply."""
    geometry = as_chain(model).srs
    if geometry is None:
        raise NotSRSError(
            f"model {model.name!r} is not spherical-revolute-spherical ({model.srs_problem}); "
            "the closed-form solver does not apply"
        )
    return geometry


def _limit_centres(model: Chain) -> tuple[FloatArray, FloatArray]:
    """Centre and half-width [rad] of each joint's limits; unlimited joints count as a full circle."""
    return limit_centres(model.lower, model.upper), half_ranges(model.lower, model.upper)


KernelModel = tuple[FloatArray, ...]


def kernel_constants(model: ArmModel | Chain) -> KernelModel:
    """Pack ``model``'s SRS geometry for the compiled kernels (once per chain; layout in ``closed_form_kernel``)."""
    return _kernel_constants(as_chain(model))


@lru_cache(maxsize=512)
def _kernel_constants(model: Chain) -> KernelModel:
    g = require_srs(model)
    centre, half = _limit_centres(model)
    triples = (g.shoulder_triple, g.wrist_triple)
    return (
        np.stack(
            [
                g.shoulder,
                g.shoulder_in_j3,
                g.elbow_in_j3,
                g.axis4_in_j3,
                g.wrist_in_j4,
                g.wrist_in_j7,
                g.up,
                g.fallback,
            ]
        ),
        np.ascontiguousarray(g.f3),
        np.ascontiguousarray(g.f7_inverse),
        np.ascontiguousarray(g.fused),
        np.stack([np.stack([t.p0, t.p1, t.p2]) for t in triples]),
        np.array([g.reach_a, g.reach_b, g.reach_c, g.elbow_branch_sign, g.elbow_normal_sign]),
        np.array([[t.rho, t.base, t.delta, t.branch_sign, np.cos(t.base), np.sin(t.base)] for t in triples]),
        np.stack([g.offsets, model.lower, model.upper, centre, half]),
        np.array(
            [
                REACH_TOLERANCE,
                GIMBAL_TOLERANCE,
                STRAIGHT_ARM_TOLERANCE,
                PARALLEL_TOLERANCE,
                MIN_SHOULDER_WRIST,
                LIMIT_TOLERANCE,
            ]
        ),
    )


def solve_at_phi(model: ArmModel | Chain, poses: FloatArray, phi: FloatArray) -> ClosedFormIK:
    """All eight closed-form solutions for hand poses (N, 4, 4) at swivel angles ``phi`` (N,) [rad].

    Poses are ``transform_hand_to_world`` with exact rotations (see :func:`swivel.pose_from_matrix`).

    Raises:
        NotSRSError: the model is not SRS.
        InvalidInputError: shapes do not match or a value is not finite.
    """
    constants = kernel_constants(model)
    poses = np.ascontiguousarray(poses, dtype=float)
    if poses.ndim != 3 or poses.shape[1:] != (4, 4):
        raise InvalidInputError(f"poses must have shape (N, 4, 4), got {poses.shape}")
    try:
        phi = np.ascontiguousarray(np.broadcast_to(np.asarray(phi, dtype=float), poses.shape[:1]))
    except ValueError as exc:
        raise InvalidInputError(f"phi must be a scalar or have shape ({poses.shape[0]},)") from exc
    if not (np.all(np.isfinite(poses)) and np.all(np.isfinite(phi))):
        raise InvalidInputError("poses and phi must be finite")
    n, branches = poses.shape[0], len(BRANCHES)
    result = ClosedFormIK(
        q=np.empty((n, branches, 7)),
        within_limits=np.empty((n, branches), dtype=bool),
        position_error=np.empty((n, branches)),
        orientation_error=np.empty((n, branches)),
        reachable=np.empty(n, dtype=bool),
        reach_excess=np.empty(n),
        shoulder_singular=np.empty((n, branches), dtype=bool),
        elbow_singular=np.empty(n, dtype=bool),
        wrist_singular=np.empty((n, branches), dtype=bool),
        phi_fallback=np.empty(n, dtype=bool),
        phi=wrap_to_pi(phi),
    )
    solve_batch(
        poses,
        phi,
        constants,
        result.q,
        result.within_limits,
        result.position_error,
        result.orientation_error,
        result.reachable,
        result.reach_excess,
        result.shoulder_singular,
        result.elbow_singular,
        result.wrist_singular,
        result.phi_fallback,
    )
    for limit in model.coupled_limits:  # the kernel checks the per-joint limits
        result.within_limits[...] &= coupled_inside(limit, result.q, LIMIT_TOLERANCE)
    if model.wrist_region is not None:
        from swivel.solvers.wrist import region_within

        result.within_limits[...] &= region_within(model, result.q, LIMIT_TOLERANCE)
    return result


class ReachResult(Protocol):
    """Anything that reports reachability per pose (a closed-form result, a redundancy resolution, a sweep)."""

    @property
    def reachable(self) -> np.ndarray: ...

    @property
    def reach_excess(self) -> FloatArray: ...


def check_reachable(model: ArmModel | Chain, result: ReachResult, row: int = 0) -> None:
    """Raise UnreachableError (with the distance [m] outside the workspace) if pose ``row`` is unreachable."""
    if result.reachable[row]:
        return
    geometry = require_srs(model)
    excess = float(result.reach_excess[row])
    if excess == 0.0:
        raise UnreachableError(
            "pose is degenerate: the wrist centre coincides with the shoulder centre (arm folded onto "
            "itself), where no swivel angle is defined",
            distance=0.0,
        )
    raise UnreachableError(
        f"pose is out of reach: the wrist centre is {excess:.6g} m outside the reachable shell "
        f"({geometry.min_reach:.6g} m to {geometry.max_reach:.6g} m from the shoulder centre)",
        distance=excess,
    )
