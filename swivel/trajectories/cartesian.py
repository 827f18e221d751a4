"""Cartesian paths: every sample an exact closed-form IK solution of a path point, with a phi policy.

Planning in three steps. (1) A dense grid along the path (GRID_SPACING apart) is solved continuously (each
point on the branch nearest the previous one, so a crossing of a wrist or shoulder gimbal is followed),
phi chosen by the policy; the grid gives q(s) and its derivatives along the path parameter s and shows
where the path is unreachable, blocked or crosses a singularity. (2) The path speed s(t) of each section
is the time-optimal jerk-limited motion along it (:mod:`swivel.trajectories.path_timing`: collocation with
every joint's velocity, acceleration and jerk and the hand's speed and acceleration bounded, then stretched
in time until a dense check finds every limit held). (3) Each sample time is mapped to s, the hand pose
there is solved exactly at the interpolated phi, on the branch nearest the grid's configuration.
With ``linear`` interpolation each straight piece is a section (the hand stops at each given pose, a
corner); with ``none`` the poses are one dense path travelled without stopping.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy.interpolate import CubicSpline

from swivel.deadline import Deadline
from swivel.errors import InvalidInputError, PathError
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import solve_at_phi
from swivel.solvers.redundancy import Objective, resolve
from swivel.trajectories.limits import KinematicLimits
from swivel.trajectories.path import PosePath, pose_path
from swivel.trajectories.path_timing import PathDerivatives, PathMotion, limit_excess, optimal_timing
from swivel.trajectories.samples import Samples, check_limits, sample_times
from swivel.trajectories.sampling_kernel import follow_branches, nearest_branches

CHECK_MARGIN = 2e-4  # the dense check's time stretch margin: covers peaks between its 20,000 instants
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
class CartesianLimits:
    """Optional bounds on the hand's translational speed [m/s] and acceleration [m/s^2]."""

    speed: float | None = None
    acceleration: float | None = None


@dataclass(frozen=True)
class CartesianTrajectory:
    """A time-parameterised Cartesian path.

    Attributes:
        samples: Joint samples (checked against the limits).
        waypoint_times: Instant [s] at which each given pose is reached.
        phi: Swivel angle [rad] per sample.
        hand_poses: ``transform_hand_to_world`` per sample (the path point), (K, 4, 4).
        branch: Index of the closed-form branch at the start (``BRANCHES`` order). The motion is continuous in
            joint space; through a wrist or shoulder gimbal (theta6 or theta2 through 0) the branch label of
            the configuration flips while its joint values do not jump.
        length: Path length [m of path parameter].
        hand_speed: Translational speed of the hand [m/s] per sample.
    """

    samples: Samples
    waypoint_times: FloatArray
    phi: FloatArray
    hand_poses: FloatArray
    branch: int
    length: float
    hand_speed: FloatArray

    @property
    def duration(self) -> float:
        return float(self.samples.t[-1])


@dataclass(frozen=True)
class _Grid:
    s: FloatArray
    section: np.ndarray  # section index per grid point
    phi: FloatArray
    q: FloatArray
    dq: tuple[FloatArray, FloatArray, FloatArray]  # q', q'', q''' along s


def _fail(path: PosePath, s: float, message: str) -> PathError:
    fraction = path.pose_fraction(s)
    pose = path.at(np.array([s]))[0]
    return PathError(f"{message} at {100 * fraction:.1f}% of the path (s = {s:.4f} m)", fraction, pose.tolist())


def _sections(path: PosePath, interpolation: Interpolation) -> list[tuple[float, float]]:
    if interpolation == "linear":
        return [(float(a), float(b)) for a, b in zip(path.knots[:-1], path.knots[1:], strict=True)]
    return [(0.0, path.length)]


def _grid_s(sections: list[tuple[float, float]]) -> tuple[FloatArray, np.ndarray]:
    parts, labels = [], []
    for index, (start, end) in enumerate(sections):
        count = max(MIN_GRID_INTERVALS, int(np.ceil((end - start) / GRID_SPACING))) + 1
        parts.append(np.linspace(start, end, count))
        labels.append(np.full(count, index))
    s = np.concatenate(parts)
    if s.size > MAX_GRID_POINTS:
        raise InvalidInputError(f"the path is too long: {s.size} grid points exceed {MAX_GRID_POINTS}")
    return s, np.concatenate(labels)


def _wrapped_distance(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.abs((a - b + np.pi) % (2 * np.pi) - np.pi)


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
            raise _fail(path, float(coarse[k]), reasons[state])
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
            raise _fail(path, float(coarse[k]), "the joint limits exclude every phi on the branch followed")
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
        raise _fail(path, 0.0, "the pose is out of reach")
    candidates = np.flatnonzero(first.within_limits[0])
    if candidates.size == 0:
        raise _fail(path, 0.0, "no branch is within the joint limits at this phi")
    if q0 is not None:
        score = -_wrapped_distance(first.q[0, candidates], q0).sum(axis=1)
    else:
        half = np.where(np.isfinite(model.upper - model.lower), (model.upper - model.lower) / 2, np.inf)
        q = first.q[0, candidates]
        score = (np.minimum(q - model.lower, model.upper - q) / half).min(axis=1)
    return int(candidates[int(np.argmax(score))]), phi


def _solve_grid(
    model: ArmModel, path: PosePath, sections: list[tuple[float, float]], policy: PhiPolicy, q0: FloatArray | None
) -> tuple[int, _Grid]:
    s, section = _grid_s(sections)
    poses = path.at(s)
    spacings = PHI_SPACINGS if policy.kind in ("closest_q", "max_margin") else PHI_SPACINGS[-1:]
    for attempt, spacing in enumerate(spacings):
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
) -> _Grid:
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
            raise _fail(path, float(s[int(np.argmax(flags))]), message)
    q = np.unwrap(solution.q[rows, branches], axis=0)
    step = np.abs(np.diff(q, axis=0)).max(axis=1)
    step[section[1:] != section[:-1]] = 0.0  # section ends repeat the same pose
    if np.any(step > JUMP):
        raise _fail(path, float(s[int(np.argmax(step > JUMP))]), "the joints jump (a singular crossing)")
    derivatives: list[FloatArray] = [np.zeros_like(q) for _ in range(3)]
    for index in range(section_count):
        rows = section == index
        values = q[rows]
        for order in range(3):
            values = np.gradient(values, s[rows], axis=0)
            derivatives[order][rows] = values
    return _Grid(s, section, phi, q, (derivatives[0], derivatives[1], derivatives[2]))


def _path_motion(
    grid: _Grid,
    hand: list[FloatArray],
    limits: KinematicLimits,
    cartesian: CartesianLimits,
    deadline: Deadline | None,
) -> PathMotion:
    """Each section's time-optimal s(t) (collocation), stretched until it is inside every limit."""
    timings = []
    for index in range(int(grid.section.max()) + 1):
        rows = grid.section == index
        d1, d2, d3 = (d[rows] for d in grid.dq)
        derivatives = PathDerivatives(grid.s[rows], d1, d2, d3, hand[0][rows], hand[1][rows])
        bounds = (cartesian.speed, cartesian.acceleration)
        try:
            timing = optimal_timing(derivatives, limits, *bounds, deadline=deadline)
        except (OverflowError, ZeroDivisionError) as error:  # bounds so small that s(t) leaves float range
            raise InvalidInputError(
                "the limits admit no motion along this path in a representable time (a bound is too small)"
            ) from error
        for _ in range(3):  # the excess is measured on the stretched motion itself: once is (almost) always enough
            excess = limit_excess(derivatives, timing, limits, *bounds)
            if excess <= 1.0:
                break
            timing = timing.slowed(excess)
        # between the checked instants a peak can lie a little higher (at most jerk x half a check step)
        timing = timing.slowed(1 + CHECK_MARGIN)
        timings.append(timing)
    return PathMotion(tuple(timings))


def plan_cartesian(
    model: ArmModel,
    poses: FloatArray,
    limits: KinematicLimits,
    interpolation: Interpolation = "linear",
    phi_policy: PhiPolicy | None = None,
    q0: object = None,
    cartesian_limits: CartesianLimits | None = None,
    sample_rate: float = 100.0,
    progress: Callable[[float], None] | None = None,
    deadline: Deadline | None = None,
) -> CartesianTrajectory:
    """A jerk-limited motion of the hand along a path through ``poses``, every sample an exact IK solution.

    Args:
        model: An SRS arm (the closed form is used at every point).
        poses: ``transform_hand_to_world`` of the path's poses, (M, 4, 4), M >= 2.
        limits: Joint limits (position, velocity, acceleration, jerk).
        interpolation: ``linear`` (straight pieces, stopping at each pose) or ``none`` (one dense path).
        phi_policy: How phi evolves (default ``closest_q``).
        q0: Reference configuration [rad] for the start (branch choice, ``closest_q``).
        cartesian_limits: Optional hand speed [m/s] and acceleration [m/s^2] bounds.
        sample_rate: Output rate [Hz].
        progress: Called with the fraction done, for progress bars.
        deadline: Checked between the planning steps and given to the solver as its time budget.

    Raises:
        PathError: The path cannot be followed (where and why in the message and attributes).
        InvalidInputError: Malformed inputs.
    """
    policy = phi_policy or PhiPolicy()
    cartesian = cartesian_limits or CartesianLimits()
    report = progress or (lambda fraction: None)
    reference = None
    if q0 is not None:
        reference = np.asarray(q0, dtype=float)
        if reference.shape != (model.dof,) or not np.all(np.isfinite(reference)):
            raise InvalidInputError(f"q0 must have {model.dof} finite values, got shape {reference.shape}")
    path = pose_path(np.asarray(poses, dtype=float))
    sections = _sections(path, interpolation)
    branch, grid = _solve_grid(model, path, sections, policy, reference)
    report(0.4)
    p1, p2 = hand_derivatives(path, grid)
    if deadline is not None:
        deadline.check()
    motion = _path_motion(grid, [p1, p2], limits, cartesian, deadline)
    report(0.5)
    return sample_path(model, path, grid, branch, motion, p1, interpolation, limits, sample_rate, report)


def hand_derivatives(path: PosePath, grid: _Grid) -> tuple[FloatArray, FloatArray]:
    """The hand position's first and second derivatives along s on the grid, section by section."""
    hand_grid = path.at(grid.s)[:, :3, 3]
    p1, p2 = np.zeros_like(hand_grid), np.zeros_like(hand_grid)
    for index in range(int(grid.section.max()) + 1):
        rows = grid.section == index
        p1[rows] = np.gradient(hand_grid[rows], grid.s[rows], axis=0)
        p2[rows] = np.gradient(p1[rows], grid.s[rows], axis=0)
    return p1, p2


def sample_path(
    model: ArmModel,
    path: PosePath,
    grid: _Grid,
    branch: int,
    motion: PathMotion,
    p1: FloatArray,
    interpolation: Interpolation,
    limits: KinematicLimits,
    sample_rate: float,
    report: Callable[[float], None],
) -> CartesianTrajectory:
    """Step (3): the motion sampled at ``sample_rate``, every sample solved exactly, checked against the limits."""
    sections = int(grid.section.max()) + 1
    section_ends = motion.ends
    if interpolation == "linear":
        waypoint_times = section_ends
    else:
        waypoint_times = motion.times_at(path.knots)
        waypoint_times[0], waypoint_times[-1] = 0.0, motion.duration
    times = sample_times(motion.duration, np.union1d(waypoint_times, section_ends), sample_rate)
    section_of, values = motion.at(times)
    s, sd, sdd, sddd = values.T
    s = np.clip(s, 0.0, path.length)
    hand_poses = path.at(s)
    # Interpolate along the section each sample belongs to (section ends repeat an s value on the grid).
    phi, speed_along = np.empty(times.size), np.empty(times.size)
    q_guess = np.empty((times.size, model.dof))
    derivatives = [np.empty((times.size, model.dof)) for _ in range(3)]
    for i in range(sections):
        rows, grid_rows = section_of == i, grid.section == i
        phi[rows] = np.interp(s[rows], grid.s[grid_rows], grid.phi[grid_rows])
        speed_along[rows] = np.interp(s[rows], grid.s[grid_rows], np.linalg.norm(p1[grid_rows], axis=1))
        for target, values in zip([q_guess, *derivatives], [grid.q, *grid.dq], strict=True):
            for joint in range(model.dof):
                target[rows, joint] = np.interp(s[rows], grid.s[grid_rows], values[grid_rows, joint])
    report(0.7)
    solutions = solve_at_phi(model, hand_poses, phi).q
    nearest = np.empty(times.size, dtype=np.int64)
    nearest_branches(solutions, q_guess, nearest)
    raw = solutions[np.arange(times.size), nearest]
    q = raw + 2 * np.pi * np.round((q_guess - raw) / (2 * np.pi))  # the grid's unwrapped representation
    d1, d2, d3 = derivatives
    samples = Samples(
        t=times,
        q=q,
        qd=d1 * sd[:, None],
        qdd=d2 * sd[:, None] ** 2 + d1 * sdd[:, None],
        qddd=d3 * sd[:, None] ** 3 + 3 * d2 * (sd * sdd)[:, None] + d1 * sddd[:, None],
    )
    check_limits(samples, limits)
    report(1.0)
    return CartesianTrajectory(
        samples=samples,
        waypoint_times=waypoint_times,
        phi=(phi + np.pi) % (2 * np.pi) - np.pi,
        hand_poses=hand_poses,
        branch=branch,
        length=path.length,
        hand_speed=speed_along * sd,
    )
