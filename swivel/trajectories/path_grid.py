"""Step (1) of Cartesian planning: the joint path q(s) on a dense grid along the hand path.

The grid (GRID_SPACING apart, at least MIN_GRID_INTERVALS per section) is solved continuously: each point on
the branch nearest the previous one, so a crossing of a wrist or shoulder gimbal is followed; phi follows the
policy (optimised ones from the redundancy resolution on a coarser grid, joined by a cubic spline). The grid
gives q(s) and its derivatives along the path parameter s, and shows where the path is unreachable, blocked
or crosses a singularity.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy.interpolate import CubicSpline

from swivel.deadline import Deadline, check
from swivel.errors import InvalidInputError, PathError
from swivel.kinematics.angles import angle_difference
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import solve_at_phi
from swivel.solvers.coupled import total_margin
from swivel.solvers.redundancy import Objective, resolve
from swivel.trajectories.path import PosePath
from swivel.trajectories.sampling_kernel import follow_branches

GRID_SPACING = 5e-4  # [m of path parameter] between grid points
MIN_GRID_INTERVALS = 64
MAX_GRID_POINTS = 200_000
# [m] between the points where an optimised phi is computed, coarsest first: a coarser spline is smoother
# (a faster path), a finer one follows the optimum (and the feasible set) more closely.
PHI_SPACINGS = (5e-2, 2e-2, 5e-3)
MIN_PHI_INTERVALS = 8
JUMP = 0.05  # [rad] a joint step between neighbouring grid points larger than this is a discontinuity


PhiPolicyKind = Literal["fixed", "interpolate", "closest_q", "max_margin"]
Interpolation = Literal["linear", "none"]


@dataclass(frozen=True)
class PhiPolicy:
    """How the swivel angle evolves along a Cartesian path.

    Attributes:
        kind: ``fixed`` (one phi), ``interpolate`` (one phi per given pose, linear in between),
            ``closest_q`` (each point nearest in joint space to the previous one, starting from ``q0``),
            ``max_margin`` (the largest limit margin at each point, on one branch).
        phi: [rad] for ``fixed``.
        phis: [rad] one per given pose for ``interpolate``.
    """

    kind: PhiPolicyKind = "closest_q"
    phi: float | None = None
    phis: tuple[float, ...] | None = None


@dataclass(frozen=True)
class PathGrid:
    s: FloatArray
    section: np.ndarray  # section index per grid point
    phi: FloatArray
    q: FloatArray
    dq: tuple[FloatArray, FloatArray, FloatArray]  # q', q'', q''' along s


def path_failure(path: PosePath, s: float, message: str) -> PathError:
    fraction = path.pose_fraction(s)
    pose = path.at(np.array([s]))[0]
    return PathError(f"{message} at {100 * fraction:.1f}% of the path (s = {s:.4f} m)", fraction, pose.tolist())


def sections(path: PosePath, interpolation: Interpolation) -> list[tuple[float, float]]:
    if interpolation == "linear":
        return [(float(a), float(b)) for a, b in zip(path.knots[:-1], path.knots[1:], strict=True)]
    return [(0.0, path.length)]


def _grid_s(sections: list[tuple[float, float]]) -> tuple[FloatArray, np.ndarray]:
    parts, labels = [], []
    for index, (start, end) in enumerate(sections):
        count = _section_points(start, end)
        parts.append(np.linspace(start, end, count))
        labels.append(np.full(count, index))
    s = np.concatenate(parts)
    if s.size > MAX_GRID_POINTS:
        raise InvalidInputError(f"the path is too long: {s.size} grid points exceed {MAX_GRID_POINTS}")
    return s, np.concatenate(labels)


def _wrapped_distance(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.abs(angle_difference(a, b))


def _optimised_phi(
    model: ArmModel,
    path: PosePath,
    s: FloatArray,
    section: np.ndarray,
    policy: PhiPolicy,
    q0: FloatArray | None,
    spacing: float,
) -> tuple[int, FloatArray]:
    """Branch and phi on the grid from the redundancy resolution on a coarser grid, joined by a cubic
    spline per section: the optimiser's 1e-9 rad noise would dominate third derivatives on the fine grid."""
    coarse_parts = []
    for index in range(int(section.max()) + 1):
        start, end = s[section == index][[0, -1]]
        count = max(MIN_PHI_INTERVALS, int(np.ceil((end - start) / spacing))) + 1
        coarse_parts.append((index, np.linspace(start, end, count)))
    coarse = np.concatenate([part for _, part in coarse_parts])
    objective = Objective("closest_q", q=tuple(q0)) if policy.kind == "closest_q" and q0 is not None else Objective()
    resolution = resolve(model, path.at(coarse), objective, sequence=policy.kind == "closest_q")
    reasons = {"unreachable": "the pose is out of reach", "infeasible": "the joint limits exclude every phi"}
    for k, state in enumerate(resolution.status):
        if state != "ok":
            raise path_failure(path, float(coarse[k]), reasons[state])
    # Each point's optimum on the branch that continues the previous one (its label may flip at a gimbal);
    # infeasible branches get infinite q, whose NaN distances are never the nearest.
    chosen = np.empty(coarse.size, dtype=np.int64)
    follow_branches(
        np.where(np.isfinite(resolution.best_cost)[..., None], resolution.best_q, np.inf),
        int(resolution.best_branch[0]),
        chosen,
    )
    branch = int(chosen[0])
    for k in range(coarse.size):
        if not np.isfinite(resolution.best_cost[k, chosen[k]]):
            raise path_failure(path, float(coarse[k]), "the joint limits exclude every phi on the branch followed")
    coarse_phi = np.unwrap(resolution.best_phi[np.arange(coarse.size), chosen])
    phi = np.empty(s.size)
    offset = 0
    for index, part in coarse_parts:
        rows = section == index
        phi[rows] = CubicSpline(part, coarse_phi[offset : offset + part.size])(s[rows])
        offset += part.size
    return branch, phi


def _branch_and_phi(
    model: ArmModel,
    path: PosePath,
    s: FloatArray,
    section: np.ndarray,
    poses: FloatArray,
    policy: PhiPolicy,
    q0: FloatArray | None,
    spacing: float,
) -> tuple[int, FloatArray]:
    if policy.kind == "fixed":
        if policy.phi is None:
            raise InvalidInputError("phi_policy fixed needs phi")
        phi = np.full(s.size, float(policy.phi))
    elif policy.kind == "interpolate":
        if policy.phis is None or len(policy.phis) != path.poses.shape[0]:
            raise InvalidInputError(f"phi_policy interpolate needs one phi per pose ({path.poses.shape[0]})")
        phi = np.interp(s, path.knots, np.asarray(policy.phis, dtype=float))
    else:
        return _optimised_phi(model, path, s, section, policy, q0, spacing)
    first = solve_at_phi(model, poses[:1], phi[:1])
    if not first.reachable[0]:
        raise path_failure(path, 0.0, "the pose is out of reach")
    candidates = np.flatnonzero(first.within_limits[0])
    if candidates.size == 0:
        raise path_failure(path, 0.0, "no branch is within the joint limits at this phi")
    if q0 is not None:
        score = -_wrapped_distance(first.q[0, candidates], q0).sum(axis=1)
    else:  # the limit margin of the redundancy resolution (max_margin), the one margin concept
        score = total_margin(model, first.q[0, candidates], skip_elbow=True)
    return int(candidates[int(np.argmax(score))]), phi


def solve_grid(
    model: ArmModel,
    path: PosePath,
    sections: list[tuple[float, float]],
    policy: PhiPolicy,
    q0: FloatArray | None,
    deadline: Deadline | None = None,
) -> tuple[int, PathGrid]:
    """Step (1): the branch at the start and the grid solved along the path (coarser phi splines first).

    Raises:
        PathError: Where and why the path cannot be followed.
        DeadlineExceeded: ``deadline`` expired.
    """
    s, section = _grid_s(sections)
    poses = path.at(s)
    spacings = PHI_SPACINGS if policy.kind in ("closest_q", "max_margin") else PHI_SPACINGS[-1:]
    for attempt, spacing in enumerate(spacings):
        check(deadline)
        try:
            branch, phi = _branch_and_phi(model, path, s, section, poses, policy, q0, spacing)
            return branch, _follow(model, path, s, section, poses, branch, phi, len(sections))
        except PathError:
            if attempt == len(spacings) - 1:
                raise
    raise AssertionError("unreachable")  # the loop returns or raises


def _follow(
    model: ArmModel,
    path: PosePath,
    s: FloatArray,
    section: np.ndarray,
    poses: FloatArray,
    branch: int,
    phi: FloatArray,
    section_count: int,
) -> PathGrid:
    """The grid solved at ``phi`` from ``branch``, each point on the branch nearest the previous one, or
    PathError where it cannot be followed."""
    solution = solve_at_phi(model, poses, phi)
    branches = np.empty(s.size, dtype=np.int64)
    follow_branches(solution.q, branch, branches)
    rows = np.arange(s.size)
    for flags, message in (
        (~solution.reachable, "the pose is out of reach"),
        (solution.elbow_singular, "the arm is straight (the swivel angle is undefined: a singular crossing)"),
        (~solution.within_limits[rows, branches], "the joint limits block the branch followed"),
    ):
        if flags.any():
            raise path_failure(path, float(s[int(np.argmax(flags))]), message)
    q = np.unwrap(solution.q[rows, branches], axis=0)
    step = np.abs(np.diff(q, axis=0)).max(axis=1)
    step[section[1:] != section[:-1]] = 0.0  # section ends repeat the same pose
    if np.any(step > JUMP):
        raise path_failure(path, float(s[int(np.argmax(step > JUMP))]), "the joints jump (a singular crossing)")
    derivatives: list[FloatArray] = [np.zeros_like(q) for _ in range(3)]
    for index in range(section_count):
        rows = section == index
        values = q[rows]
        for order in range(3):
            values = np.gradient(values, s[rows], axis=0)
            derivatives[order][rows] = values
    return PathGrid(s, section, phi, q, (derivatives[0], derivatives[1], derivatives[2]))


def hand_derivatives(path: PosePath, grid: PathGrid) -> tuple[FloatArray, FloatArray]:
    """The hand position's first and second derivatives along s on the grid, section by section."""
    hand_grid = path.at(grid.s)[:, :3, 3]
    p1, p2 = np.zeros_like(hand_grid), np.zeros_like(hand_grid)
    for index in range(int(grid.section.max()) + 1):
        rows = grid.section == index
        p1[rows] = np.gradient(hand_grid[rows], grid.s[rows], axis=0)
        p2[rows] = np.gradient(p1[rows], grid.s[rows], axis=0)
    return p1, p2


def grid_points(path: PosePath, interpolation: Interpolation) -> int:
    """How many grid points the planner solves for this path (known before it starts: the work grows with it)."""
    return int(sum(_section_points(start, end) for start, end in sections(path, interpolation)))


def _section_points(start: float, end: float) -> int:
    return max(MIN_GRID_INTERVALS, int(np.ceil((end - start) / GRID_SPACING))) + 1
