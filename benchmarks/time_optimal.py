"""Time-optimal references for the trajectory benchmarks: direct collocation with CasADi + IPOPT.

Cartesian paths: the planner's own collocation with four times the nodes (limits at nodes 0.5-1 mm apart,
nothing stretched: if anything slightly optimistic), and TOPP-RA (joint velocity and acceleration only, no jerk,
no hand speed, on a spline through the same joint path), a lower bound of the jerk-limited optimum.

Waypoints: each segment between two waypoints has its own duration T_k split into N equal intervals of
constant jerk per joint; positions, velocities and accelerations are integrated exactly; velocity,
acceleration and position bounds hold at the nodes (acceleration is linear within an interval, so its
bound holds everywhere), jerk bounds everywhere; minimise sum T_k. Started from stop-and-go.
Results are cached on disk (a solve takes seconds).
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

import casadi as ca
import numpy as np

from swivel.trajectories import KinematicLimits, plan_waypoints, sample_joint_trajectory
from swivel.trajectories.path import pose_path
from swivel.trajectories.path_timing import NODES, PathDerivatives, optimal_timing
from swivel.trajectories.waypoints import JointTrajectory

INTERVALS = 30  # per segment
CACHE = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "swivel" / "bench-time-optimal.json"


def _cache() -> dict[str, float]:
    try:
        return dict(json.loads(CACHE.read_text()))
    except (OSError, ValueError):
        return {}


def cached(key_data: object, compute) -> float:  # type: ignore[no-untyped-def]
    """``compute()`` once per distinct ``key_data`` (JSON-serialisable), stored in CACHE."""
    key = hashlib.sha256(json.dumps(key_data, sort_keys=True).encode()).hexdigest()[:24]
    store = _cache()
    if key not in store:
        store[key] = float(compute())
        CACHE.parent.mkdir(parents=True, exist_ok=True)
        CACHE.write_text(json.dumps(store))
    return store[key]


def _initial(trajectory: JointTrajectory, intervals: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Segment durations, node states (K+1, 3, dof) and interval jerks (K, dof) of a plan, as a start."""
    samples = sample_joint_trajectory(trajectory, 1000.0)
    durations = np.diff(trajectory.waypoint_times)
    times = np.concatenate(
        [
            start + d * np.arange(intervals) / intervals
            for start, d in zip(trajectory.waypoint_times, durations, strict=False)
        ]
        + [[trajectory.duration]]
    )
    states = np.stack(
        [
            np.stack([np.interp(times, samples.t, x[:, j]) for j in range(x.shape[1])], 1)
            for x in (samples.q, samples.qd, samples.qdd)
        ],
        1,
    )
    jerk = np.diff(states[:, 2], axis=0) / np.diff(times)[:, None]
    return durations, states, jerk


def waypoint_reference(waypoints: np.ndarray, limits: KinematicLimits, intervals: int = INTERVALS) -> float:
    """Collocation duration [s] through ``waypoints`` at rest at both ends, started from stop-and-go (from
    Swivel's own plan it reaches the same optimum on every problem tried), cached."""

    def compute() -> float:
        start = plan_waypoints(waypoints, limits, optimise=False)
        return _solve(waypoints, limits, _initial(start, intervals), intervals)

    key = [np.round(waypoints, 12).tolist(), [np.round(x, 12).tolist() for x in _limit_arrays(limits)], intervals]
    return cached(key, compute)


def _limit_arrays(limits: KinematicLimits) -> list[np.ndarray]:
    return [limits.lower, limits.upper, limits.velocity, limits.acceleration, limits.jerk]


def _solve(waypoints: np.ndarray, limits: KinematicLimits, start, intervals: int) -> float:  # type: ignore[no-untyped-def]
    segments, dof = waypoints.shape[0] - 1, waypoints.shape[1]
    nodes = segments * intervals
    opti = ca.Opti()
    T = opti.variable(segments)
    X = opti.variable(3 * dof, nodes + 1)  # q, v, a stacked
    J = opti.variable(dof, nodes)
    q, v, a = X[:dof, :], X[dof : 2 * dof, :], X[2 * dof :, :]
    h = ca.repmat(ca.kron(T, np.ones((intervals, 1))).T / intervals, dof, 1)  # (dof, nodes)
    q0, v0, a0 = q[:, :-1], v[:, :-1], a[:, :-1]
    opti.subject_to(q[:, 1:] == q0 + h * v0 + h**2 / 2 * a0 + h**3 / 6 * J)
    opti.subject_to(v[:, 1:] == v0 + h * a0 + h**2 / 2 * J)
    opti.subject_to(a[:, 1:] == a0 + h * J)
    for i in range(segments + 1):
        opti.subject_to(q[:, i * intervals] == waypoints[i])
    for x in (v, a):
        opti.subject_to(x[:, 0] == 0)
        opti.subject_to(x[:, nodes] == 0)
    opti.subject_to(opti.bounded(limits.lower[:, None], q, limits.upper[:, None]))
    opti.subject_to(opti.bounded(-limits.velocity[:, None], v, limits.velocity[:, None]))
    opti.subject_to(opti.bounded(-limits.acceleration[:, None], a, limits.acceleration[:, None]))
    opti.subject_to(opti.bounded(-limits.jerk[:, None], J, limits.jerk[:, None]))
    opti.subject_to(T >= 1e-3)
    opti.minimize(ca.sum1(T))
    durations, states, jerk = start
    opti.set_initial(T, durations)
    opti.set_initial(X, states.reshape(nodes + 1, 3 * dof).T)
    opti.set_initial(J, jerk.T)
    opti.solver(
        "ipopt", {"print_time": False, "expand": True}, {"print_level": 0, "sb": "yes", "max_iter": 3000, "tol": 1e-9}
    )
    try:
        solution = opti.solve()
    except RuntimeError:
        return float("inf")
    return float(np.sum(solution.value(T)))


def _section_derivatives(model, poses, limits, q0, policy) -> list[PathDerivatives]:  # type: ignore[no-untyped-def]
    from swivel.trajectories import cartesian

    path = pose_path(poses)
    sections = cartesian._sections(path, "linear")
    _, grid = cartesian._solve_grid(model, path, sections, policy, q0)
    out = []
    for index in range(len(sections)):
        rows = grid.section == index
        hand = path.at(grid.s[rows])[:, :3, 3]
        p1 = np.gradient(hand, grid.s[rows], axis=0)
        out.append(
            PathDerivatives(grid.s[rows], *(d[rows] for d in grid.dq), p1, np.gradient(p1, grid.s[rows], axis=0))
        )
    return out


def cartesian_reference(model, poses, limits, q0, speed, policy, toppra: bool = False) -> float:  # type: ignore[no-untyped-def]
    """Collocation with 4x the nodes (or, with ``toppra``, the TOPP-RA v/a lower bound) duration [s] of a
    one-piece Cartesian line."""
    if toppra:
        return _toppra_path(model, poses, limits, q0, policy)
    (derivatives,) = _section_derivatives(model, poses, limits, q0, policy)
    timing = optimal_timing(derivatives, limits, speed, nodes=4 * NODES, solver_time=600.0)
    if timing.jerk.size != 4 * NODES:
        raise RuntimeError("the reference collocation did not converge")
    return timing.duration


def _toppra_path(model, poses, limits, q0, policy) -> float:  # type: ignore[no-untyped-def]
    import logging

    import toppra
    import toppra.algorithm
    import toppra.constraint

    from swivel.trajectories import cartesian

    logging.getLogger("toppra").setLevel(logging.ERROR)
    path = pose_path(poses)
    _, grid = cartesian._solve_grid(model, path, cartesian._sections(path, "linear"), policy, q0)
    s = grid.s - grid.s[0]
    every = np.unique(np.append(np.arange(0, s.size, 4), s.size - 1))
    spline = toppra.SplineInterpolator(s[every], grid.q[every])
    constraints = [
        toppra.constraint.JointVelocityConstraint(np.stack([-limits.velocity, limits.velocity], axis=1)),
        toppra.constraint.JointAccelerationConstraint(np.stack([-limits.acceleration, limits.acceleration], axis=1)),
    ]
    instance = toppra.algorithm.TOPPRA(constraints, spline, gridpoints=np.linspace(0, s[-1], 801))
    trajectory = instance.compute_trajectory()
    return float(trajectory.duration) if trajectory is not None else float("nan")
