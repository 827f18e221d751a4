"""Time-optimal references for the trajectory benchmarks: direct collocation with CasADi + IPOPT.

Cartesian paths: direct collocation (the planner of issue 16's first branch) with 480 nodes (limits at nodes
0.5-1 mm apart, nothing stretched: if anything slightly optimistic), and TOPP-RA (joint velocity and
acceleration only, no jerk,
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
from typing import Any

import casadi as ca
import numpy as np

from swivel.kinematics.rotations import FloatArray
from swivel.trajectories import KinematicLimits, plan_waypoints, sample_joint_trajectory
from swivel.trajectories.path import pose_path
from swivel.trajectories.path_timing import (
    PathDerivatives,
    PathTiming,
    _integrate,
    _land_exactly,
    conservative_timing,
)
from swivel.trajectories.waypoints import JointTrajectory

INTERVALS = 30  # per segment
REFERENCE_NODES = 480  # collocation intervals of the Cartesian reference (0.5-1 mm apart)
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
    from swivel.trajectories import path_grid

    path = pose_path(poses)
    sections = path_grid.sections(path, "linear")
    _, grid = path_grid.solve_grid(model, path, sections, policy, q0)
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
    timing = collocation_timing(derivatives, limits, speed, solver_time=600.0)
    if timing.jerk.size != REFERENCE_NODES:
        raise RuntimeError("the reference collocation did not converge")
    return timing.duration


def _toppra_path(model, poses, limits, q0, policy) -> float:  # type: ignore[no-untyped-def]
    import logging

    import toppra
    import toppra.algorithm
    import toppra.constraint

    from swivel.trajectories import path_grid

    logging.getLogger("toppra").setLevel(logging.ERROR)
    path = pose_path(poses)
    _, grid = path_grid.solve_grid(model, path, path_grid.sections(path, "linear"), policy, q0)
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


def _resampled(timing: PathTiming, s_nodes: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Durations between the instants ``timing`` passes ``s_nodes`` and its states there (start values)."""
    fine = np.linspace(0.0, timing.duration, 20 * s_nodes.size)
    values = timing.at(fine)
    times = np.interp(s_nodes, np.maximum.accumulate(values[:, 0]), fine)
    times[0], times[-1] = 0.0, timing.duration
    return np.diff(times), timing.at(times)


def collocation_timing(
    path: PathDerivatives,
    limits: KinematicLimits,
    speed: float | None = None,
    hand_acceleration: float | None = None,
    nodes: int = REFERENCE_NODES,
    solver_time: float = 600.0,
) -> PathTiming:
    """The collocation's time-optimal s(t) (limits met at its nodes, nothing stretched); the conservative
    motion if it fails (Swivel's product planner before issue 16's follow-up used this with 120 nodes)."""
    start = conservative_timing(path, limits, speed)
    s_nodes = np.linspace(path.s[0], path.s[-1], nodes + 1)
    length = float(s_nodes[-1] - s_nodes[0])
    h0, state0 = _resampled(start, s_nodes - s_nodes[0])
    h0 = np.maximum(h0, 1e-6)
    d1, d2, d3, p1, p2 = path.at(s_nodes)
    opti = ca.Opti()
    h, sd, sdd, u = opti.variable(nodes), opti.variable(nodes + 1), opti.variable(nodes + 1), opti.variable(nodes)
    step = np.diff(s_nodes)
    opti.subject_to(h * sd[:-1] + h**2 / 2 * sdd[:-1] + h**3 / 6 * u == ca.DM(step))
    opti.subject_to(sd[1:] == sd[:-1] + h * sdd[:-1] + h**2 / 2 * u)
    opti.subject_to(sdd[1:] == sdd[:-1] + h * u)
    for x in (sd, sdd):
        opti.subject_to(x[0] == 0)
        opti.subject_to(x[nodes] == 0)
    with np.errstate(divide="ignore"):
        top = np.min(limits.velocity / np.abs(d1), axis=1)
        if speed is not None:
            top = np.minimum(top, speed / np.linalg.norm(p1, axis=1))
    opti.subject_to(opti.bounded(0, sd, np.minimum(top, 1e6)))
    opti.subject_to(h >= 1e-6)
    u_before, u_after = ca.vertcat(0, u), ca.vertcat(u, 0)
    for j in range(limits.dof):
        acc = d2[:, j] * sd**2 + d1[:, j] * sdd
        opti.subject_to(opti.bounded(-limits.acceleration[j], acc, limits.acceleration[j]))
        curvature = d3[:, j] * sd**3 + 3 * d2[:, j] * sd * sdd
        for jerk_s in (u_before, u_after):
            opti.subject_to(opti.bounded(-limits.jerk[j], curvature + d1[:, j] * jerk_s, limits.jerk[j]))
    if hand_acceleration is not None:
        hand = [ca.DM(p2[:, i]) * sd**2 + ca.DM(p1[:, i]) * sdd for i in range(3)]
        opti.subject_to(hand[0] ** 2 + hand[1] ** 2 + hand[2] ** 2 <= hand_acceleration**2)
    opti.minimize(ca.sum1(h))
    opti.set_initial(h, h0)
    opti.set_initial(sd, state0[:, 1])
    opti.set_initial(sdd, state0[:, 2])
    opti.set_initial(u, np.diff(state0[:, 2]) / h0)
    options: dict[str, Any] = {"print_level": 0, "sb": "yes", "max_cpu_time": solver_time, "tol": 1e-8, "max_iter": 500}
    opti.solver("ipopt", {"print_time": False, "expand": True}, options)
    try:
        solution = opti.solve()
        durations, jerk = np.asarray(solution.value(h)).ravel(), np.asarray(solution.value(u)).ravel()
    except RuntimeError:
        return start
    if not (np.all(np.isfinite(durations)) and np.all(durations > 0)):
        return start
    jerk = _land_exactly(durations, jerk, length)
    state = _integrate(durations, jerk)
    state[:, 0] += s_nodes[0]
    return PathTiming(np.concatenate([[0.0], np.cumsum(durations)]), state, jerk)
