"""The Cartesian path timing before issue 16 (kept for the benchmark's comparison): 2-cm sub-sections.

The path speed s(t) of each section was a jerk-limited motion in one dimension through sub-sections of
SUBSECTION_LENGTH, each with constant bounds on sd, sdd, sddd keeping every joint inside its limits anywhere on
it (conservative within a sub-section), joined without stopping by the (old) multi-waypoint planner. The grid,
the phi policy and the sampling are today's (swivel.trajectories.cartesian).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from benchmarks.baseline.old_waypoints import plan_states
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.cartesian import CartesianLimits, CartesianTrajectory, PhiPolicy, _sample_times, sample_path
from swivel.trajectories.limits import KinematicLimits
from swivel.trajectories.path import pose_path
from swivel.trajectories.path_grid import PathGrid as _Grid
from swivel.trajectories.path_grid import hand_derivatives
from swivel.trajectories.path_grid import sections as _sections
from swivel.trajectories.path_grid import solve_grid as _solve_grid
from swivel.trajectories.path_timing import speed_bounds
from swivel.trajectories.segments import Segment, SegmentPlanner, evaluate

SUBSECTION_LENGTH = 0.02  # [m of path parameter] each with its own path-speed bounds
MAX_SUBSECTIONS = 64  # per section
DERIVATIVE_MARGIN = 1.01  # grid derivative bounds are inflated by this factor

__all__ = ["CartesianLimits", "plan_cartesian"]


@dataclass(frozen=True)
class _PathMotion:
    segments: tuple[Segment, ...]
    starts: FloatArray  # start time of each segment [s], plus the end time
    section: np.ndarray  # section index per segment

    @property
    def duration(self) -> float:
        return float(self.starts[-1])

    @property
    def ends(self) -> FloatArray:
        last = [np.flatnonzero(self.section == i)[-1] + 1 for i in range(int(self.section.max()) + 1)]
        return np.concatenate([[0.0], self.starts[last]])

    def at(self, times: FloatArray) -> tuple[np.ndarray, FloatArray]:
        index = np.clip(np.searchsorted(self.starts, times, side="right") - 1, 0, len(self.segments) - 1)
        motion = np.zeros((times.size, 4))
        for i, segment in enumerate(self.segments):
            rows = index == i
            if rows.any():
                motion[rows] = np.hstack(evaluate(segment, times[rows] - self.starts[i]))
        return self.section[index], motion

    def times_at(self, s_targets: FloatArray) -> FloatArray:
        fine = np.linspace(0.0, self.duration, 50_001)
        return np.interp(s_targets, np.maximum.accumulate(self.at(fine)[1][:, 0]), fine)


def _path_limits(grid: _Grid, rows: np.ndarray, start: float, end: float, limits, cartesian, hand) -> KinematicLimits:  # type: ignore[no-untyped-def]
    d1, d2, d3 = (DERIVATIVE_MARGIN * np.abs(d[rows]).max(axis=0) for d in grid.dq)
    velocity, acceleration, jerk = limits.velocity, limits.acceleration, limits.jerk
    if cartesian.speed is not None or cartesian.acceleration is not None:
        norms = [DERIVATIVE_MARGIN * np.linalg.norm(v[rows], axis=1).max() for v in hand]
        d1, d2, d3 = np.append(d1, norms[0]), np.append(d2, norms[1]), np.append(d3, 0.0)
        velocity = np.append(velocity, cartesian.speed or np.inf)
        acceleration = np.append(acceleration, cartesian.acceleration or np.inf)
        jerk = np.append(jerk, np.inf)
    speed, accel, jerk_s = speed_bounds(d1, d2, d3, velocity, acceleration, jerk)
    return KinematicLimits(
        np.array([start]), np.array([end]), np.array([speed]), np.array([accel]), np.array([jerk_s]), ("path",)
    )


def _path_motion(grid: _Grid, sections, limits, cartesian, hand) -> _PathMotion:  # type: ignore[no-untyped-def]
    segments: list[Segment] = []
    owners: list[int] = []
    for index, (start, end) in enumerate(sections):
        on_section = grid.section == index
        count = int(np.clip(np.ceil((end - start) / SUBSECTION_LENGTH), 1, MAX_SUBSECTIONS))
        sub = np.linspace(start, end, count + 1)
        planners = []
        for lo, hi in itertools.pairwise(sub):
            inside = np.flatnonzero(on_section & (grid.s >= lo) & (grid.s <= hi))
            rows = np.zeros_like(on_section)
            rows[max(inside[0] - 1, int(np.flatnonzero(on_section)[0])) : inside[-1] + 2] = True
            rows &= on_section
            planners.append(SegmentPlanner(_path_limits(grid, rows, lo, hi, limits, cartesian, hand)))
        zeros = np.zeros((sub.size, 1))
        plan = plan_states(planners, sub[:, None], zeros, zeros.copy())
        segments += plan.segments
        owners += [index] * len(plan.segments)
    durations = np.array([segment.duration for segment in segments])
    return _PathMotion(tuple(segments), np.concatenate([[0.0], np.cumsum(durations)]), np.array(owners))


def plan_cartesian(
    model: ArmModel,
    poses: FloatArray,
    limits: KinematicLimits,
    interpolation="linear",  # type: ignore[no-untyped-def]
    phi_policy: PhiPolicy | None = None,
    q0: object = None,
    cartesian_limits: CartesianLimits | None = None,
    sample_rate: float = 100.0,
) -> CartesianTrajectory:
    """Today's plan_cartesian with the sub-section path timing of before."""
    cartesian = cartesian_limits or CartesianLimits()
    reference = None if q0 is None else np.asarray(q0, dtype=float)
    path = pose_path(np.asarray(poses, dtype=float))
    sections = _sections(path, interpolation)
    branch, grid = _solve_grid(model, path, sections, phi_policy or PhiPolicy(), reference)
    p1, p2 = hand_derivatives(path, grid)
    motion = _path_motion(grid, sections, limits, cartesian, np.array([p1, p2]))
    times, waypoint_times = _sample_times(path, motion, interpolation, sample_rate, None)  # type: ignore[arg-type]
    return sample_path(model, path, grid, branch, motion, p1, times, waypoint_times, limits, lambda f: None)  # type: ignore[arg-type]
