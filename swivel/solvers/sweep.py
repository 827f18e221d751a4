"""Joint angles along the self-motion: theta_i(phi) for every branch (the thesis's graphs R-1 to R-10)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.deadline import Deadline, check
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import solve_at_phi
from swivel.solvers.redundancy import resolve


@dataclass(frozen=True)
class Sweep:
    """theta(phi) of one pose.

    Attributes:
        phi: Swivel angles [rad] from -pi in steps, shape (P,).
        q: Joint values [rad] as the solver returns them (P, 8, 7); ``q_unwrapped`` continuous along phi.
        within_limits: (P, 8).
        intervals: Exact feasible phi intervals per branch (see ``redundancy.resolve``).
        reachable, reach_excess: Whether the pose is reachable and how far [m] the wrist centre lies outside
            the workspace (shape (1,) each, as in the closed-form result).
    """

    phi: FloatArray
    q: FloatArray
    q_unwrapped: FloatArray
    within_limits: np.ndarray
    intervals: list[list[tuple[float, float]]]
    reachable: np.ndarray
    reach_excess: FloatArray


#: Swivel angles per closed-form call: ``deadline`` is checked between chunks.
SWEEP_CHUNK = 4096


def sweep_points(step: float) -> int:
    """How many swivel angles a sweep at ``step`` [rad] samples (known before the work: the budget)."""
    return int(np.arange(-np.pi, np.pi, step).size)


def sweep_phi(model: ArmModel, pose: FloatArray, step: float, *, deadline: Deadline | None = None) -> Sweep:
    """Sample phi in [-pi, pi) at ``step`` [rad] for hand pose (4, 4); intervals are exact, not sampled.

    Raises:
        DeadlineExceeded: ``deadline`` expired or was cancelled (checked between chunks of angles).
    """
    phi = np.arange(-np.pi, np.pi, step)
    q, within = [], []
    for start in range(0, phi.size, SWEEP_CHUNK):
        check(deadline)
        part = phi[start : start + SWEEP_CHUNK]
        result = solve_at_phi(model, np.repeat(pose[None], part.size, 0), part)
        q.append(result.q)
        within.append(result.within_limits)
    resolution = resolve(model, pose[None])
    return Sweep(
        phi=phi,
        q=np.concatenate(q),
        q_unwrapped=np.unwrap(np.concatenate(q), axis=0),
        within_limits=np.concatenate(within),
        intervals=resolution.intervals_of(0),
        reachable=resolution.reachable,
        reach_excess=resolution.reach_excess,
    )
