"""The use case "IK at a pose", assembled once for the HTTP API, the CLI and the library.

Closed-form IK of an SRS model at a hand pose: resolve the redundancy (exact feasible swivel-angle intervals,
phi optimised for an objective), check reachability and feasibility, rank the branches, solve at each
branch's optimal phi; or solve at a given phi and, when no branch is inside the limits, say why and where phi
is feasible. The answer (:class:`IKAnswer`) carries the solutions, their limit margins, the feasible
intervals and the reasons for failure as plain data (radians, metres); the API and the CLI only translate it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from swivel.deadline import Deadline
from swivel.errors import InfeasibleError
from swivel.kinematics.limit_check import Violation, violations
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.angles import wrap_to_pi
from swivel.solvers.closed_form import BRANCHES, ClosedFormIK, check_reachable, require_srs, solve_at_phi
from swivel.solvers.coupled import total_margin
from swivel.solvers.redundancy import Objective, Resolution, blocking_message, resolve

#: One pose's outcome: solved, outside the reachable shell, or reachable but excluded by the limits for every
#: phi (``infeasible``), or (at a given phi) no branch inside the limits at that phi (``outside_limits``).
Status = Literal["ok", "unreachable", "infeasible", "outside_limits"]
#: Singularity flags, in the order answers list them.
SINGULAR_FLAGS = ("shoulder", "elbow", "wrist", "phi_reference")


@dataclass(frozen=True, slots=True)
class Solution:
    """One closed-form solution.

    Attributes:
        q: Joint values [rad], shape (7,).
        phi: Swivel angle [rad] in (-pi, pi].
        branch: Index into ``BRANCHES`` (shoulder, elbow, wrist signs).
        within_limits: Whether q is inside the joint (and coupled) limits.
        position_error: |FK(q) - target| [m].
        orientation_error: Rotation angle between FK(q) and the target [rad].
        limit_margin: Smallest normalised distance to a limit (1 centred, 0 on a limit, negative outside).
        singular: The degenerate cases flagged (a subset of ``SINGULAR_FLAGS``).
    """

    q: FloatArray
    phi: float
    branch: int
    within_limits: bool
    position_error: float
    orientation_error: float
    limit_margin: float
    singular: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class IKAnswer:
    """The answer for one pose.

    Attributes:
        status: See :data:`Status`.
        solutions: Best first (optimised phi: the best, then the best of each other feasible branch; given
            phi: the branches inside the limits, or all eight with ``respect_limits=False``).
        feasible_phi: Per branch, the exact feasible phi intervals [rad] (None when not computed).
        phi: The phi solved at [rad] when one was given (wrapped into (-pi, pi]).
        phi_requested: The given phi [rad] when it had to be wrapped, else None.
        outside: ``outside_limits``: per branch, the limits it breaks at ``phi``.
        resolution: The redundancy resolution behind the answer (None at a given phi that solved).
        model: The model solved for.
        row: The pose's row in ``resolution``.
    """

    status: Status
    model: ArmModel
    solutions: list[Solution] = field(default_factory=list)
    feasible_phi: list[list[tuple[float, float]]] | None = None
    phi: float | None = None
    phi_requested: float | None = None
    outside: list[list[Violation]] | None = None
    resolution: Resolution | None = None
    row: int = 0

    @property
    def closest_branch(self) -> int:
        """``outside_limits``: the branch that breaks the fewest limits (the first of equals)."""
        assert self.outside is not None
        return min(range(len(self.outside)), key=lambda b: len(self.outside[b]))  # type: ignore[index]

    @property
    def feasible_anywhere(self) -> bool:
        """Whether some phi is feasible on some branch (False when the limits exclude every phi)."""
        return self.resolution is not None and self.resolution.status_of(self.row) != "infeasible"

    def reason(self, degrees: bool = False) -> str | None:
        """Why the pose did not solve (``unreachable``, ``infeasible``), in radians or degrees; else None."""
        if self.status == "unreachable" and self.resolution is not None:
            excess = self.resolution.reach_excess[self.row]
            return f"the wrist centre is {excess:.6g} m outside the reachable shell"
        if self.status == "infeasible" and self.resolution is not None:
            return blocking_message(self.model, self.resolution, self.row, degrees)
        return None

    def infeasible_error(self) -> InfeasibleError:
        """The ``infeasible`` outcome as the library's error, with the closest configuration found."""
        resolution = self.resolution
        assert resolution is not None
        return InfeasibleError(
            blocking_message(self.model, resolution, self.row),
            closest={
                "q": resolution.closest_q[self.row].tolist(),
                "phi": float(resolution.closest_phi[self.row]),
                "violation": float(resolution.closest_violation[self.row]),
            },
        )


def solve_ik(
    model: ArmModel,
    transform_hand_to_world: FloatArray,
    phi: float | None = None,
    objective: Objective | None = None,
    respect_limits: bool = True,
) -> IKAnswer:
    """Closed-form IK of one pose: at ``phi``, or with phi optimised for ``objective`` (default max_margin).

    Args:
        model: An SRS model (else NotSRSError).
        transform_hand_to_world: The hand pose [m], shape (4, 4).
        phi: Swivel angle [rad] (any value: wrapped into (-pi, pi]); None to optimise it.
        objective: What "best" means when phi is free.
        respect_limits: At ``phi``: keep only the branches inside the limits.

    Returns:
        The answer; ``status`` is ``ok``, ``infeasible`` (phi free) or ``outside_limits`` (at phi).

    Raises:
        UnreachableError: The wrist centre is outside the reachable shell.
    """
    require_srs(model)
    pose = np.asarray(transform_hand_to_world, dtype=float).reshape(1, 4, 4)
    if phi is not None:
        return _at_phi(model, pose, phi, respect_limits)
    resolution = resolve(model, pose, objective or Objective())
    check_reachable(model, resolution)
    if resolution.status_of(0) == "infeasible":
        return IKAnswer("infeasible", model, feasible_phi=resolution.intervals_of(0), resolution=resolution)
    return IKAnswer(
        "ok",
        model,
        solutions=best_solutions(model, pose, resolution, [0], all_branches=True)[0],
        feasible_phi=resolution.intervals_of(0),
        resolution=resolution,
    )


def solve_ik_batch(
    model: ArmModel,
    transforms_hand_to_world: FloatArray,
    objective: Objective | None = None,
    sequence: bool = False,
    deadline: Deadline | None = None,
) -> list[IKAnswer]:
    """Closed-form IK of many poses with phi optimised: per pose the best solution, or why there is none.

    Args:
        model: An SRS model (else NotSRSError).
        transforms_hand_to_world: Hand poses [m], shape (N, 4, 4).
        objective: What "best" means (default max_margin).
        sequence: Each pose after the first minimises the joint distance to the previous answer.
        deadline: Checked between chunks of work (DeadlineError when it passes).

    Returns:
        One answer per pose (``ok`` with one solution, ``unreachable`` or ``infeasible``); no feasible
        intervals (ask :func:`solve_ik` for one pose's).
    """
    require_srs(model)
    poses = np.asarray(transforms_hand_to_world, dtype=float)
    resolution = resolve(model, poses, objective or Objective(), sequence=sequence, deadline=deadline)
    statuses = resolution.status
    rows = [i for i, status in enumerate(statuses) if status == "ok"]
    solutions = best_solutions(model, poses, resolution, rows, all_branches=False)
    return [
        IKAnswer(status, model, solutions=solutions.get(row, []), resolution=resolution, row=row)  # type: ignore[arg-type]
        for row, status in enumerate(statuses)
    ]


def best_solutions(
    model: ArmModel, poses: FloatArray, resolution: Resolution, rows: Sequence[int], all_branches: bool
) -> dict[int, list[Solution]]:
    """The solutions at each feasible branch's optimal phi (best first; only the best without
    ``all_branches``), for the given rows of ``resolution``."""
    pairs = [
        (row, b)
        for row in rows
        for b in (resolution.ranked_branches(row) if all_branches else resolution.ranked_branches(row)[:1])
    ]
    out: dict[int, list[Solution]] = {row: [] for row in rows}
    if not pairs:
        return out
    index = np.array(pairs)
    closed = solve_at_phi(model, poses[index[:, 0]], resolution.best_phi[index[:, 0], index[:, 1]])
    for k, (row, branch) in enumerate(pairs):
        out[row].append(solution_of(model, closed, k, branch))
    return out


def solution_of(model: ArmModel, result: ClosedFormIK, row: int, branch: int) -> Solution:
    """Branch ``branch`` of pose ``row`` of a closed-form result."""
    flags = (
        result.shoulder_singular[row, branch],
        result.elbow_singular[row],
        result.wrist_singular[row, branch],
        result.phi_fallback[row],
    )
    q = result.q[row, branch]
    return Solution(
        q=q,
        phi=float(result.phi[row]),
        branch=branch,
        within_limits=bool(result.within_limits[row, branch]),
        position_error=float(result.position_error[row, branch]),
        orientation_error=float(result.orientation_error[row, branch]),
        limit_margin=float(total_margin(model, q, skip_elbow=False)),
        singular=tuple(name for name, flag in zip(SINGULAR_FLAGS, flags, strict=True) if flag),
    )


def _at_phi(model: ArmModel, pose: FloatArray, phi: float, respect_limits: bool) -> IKAnswer:
    """The branches at ``phi`` (wrapped into (-pi, pi]); with none inside the limits, why and where phi is
    feasible."""
    inside = -np.pi < phi <= np.pi
    solved = phi if inside else float(wrap_to_pi(np.array(phi)))
    requested = None if inside else phi
    result = solve_at_phi(model, pose, np.array([solved]))
    check_reachable(model, result)
    branches = [b for b in range(len(BRANCHES)) if result.within_limits[0, b] or not respect_limits]
    solutions = [solution_of(model, result, 0, b) for b in branches]
    if solutions or not respect_limits:
        return IKAnswer("ok", model, solutions=solutions, phi=float(result.phi[0]), phi_requested=requested)
    resolution = resolve(model, pose)
    return IKAnswer(
        "outside_limits",
        model,
        feasible_phi=resolution.intervals_of(0),
        phi=solved,
        phi_requested=requested,
        outside=[violations(model, result.q[0, b]) for b in range(len(BRANCHES))],
        resolution=resolution,
    )


def joint_margins(model: ArmModel, q: FloatArray) -> FloatArray:
    """Per-joint normalised limit margins of configurations q (..., n): distance to the nearer limit over the
    half-range (1 centred, 0 on a limit, negative outside); NaN for a joint without a margin (unlimited, or
    limits a turn or more apart). The smallest of them, capped at 1, is a solution's ``limit_margin`` when the
    model has no coupled limits (the redundancy resolution's margin)."""
    half = 0.5 * (model.upper - model.lower)
    counted = np.isfinite(half) & (half < np.pi)
    q = np.asarray(q, dtype=float)
    distance = np.minimum(q - model.lower, model.upper - q)
    with np.errstate(invalid="ignore"):
        return np.where(counted, distance / np.where(counted, half, 1.0), np.nan)
