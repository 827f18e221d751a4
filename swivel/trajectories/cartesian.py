"""Cartesian paths: every sample an exact closed-form IK solution of a path point, with a phi policy.

Planning in three steps. (1) The joint path q(s) on a dense grid along the hand path
(:mod:`swivel.trajectories.path_grid`). (2) The path speed s(t) of each section: near time-optimal and
jerk-limited (:mod:`swivel.trajectories.path_timing`: sequential LPs with every joint's velocity,
acceleration and jerk and the hand's speed and acceleration bounded), stretched in time until a dense check
(:mod:`swivel.trajectories.path_check`) finds every limit held. (3) Each sample time is mapped to s, the hand
pose there is solved exactly at the interpolated phi, on the branch nearest the grid's configuration.
With ``linear`` interpolation each straight piece is a section (the hand stops at each given pose, a
corner); with ``none`` the poses are one dense path travelled without stopping.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from swivel.deadline import Deadline, check
from swivel.errors import InvalidInputError
from swivel.kinematics.angles import wrap_to_pi
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import solve_at_phi
from swivel.trajectories.limits import KinematicLimits
from swivel.trajectories.path import PosePath, pose_path
from swivel.trajectories.path_check import limit_excess
from swivel.trajectories.path_grid import (
    Interpolation,
    PathGrid,
    PhiPolicy,
    PhiPolicyKind,
    hand_derivatives,
    sections,
    solve_grid,
)
from swivel.trajectories.path_timing import PathDerivatives, PathTiming, optimal_timing
from swivel.trajectories.samples import Samples, check_limits, sample_times
from swivel.trajectories.sampling_kernel import nearest_branches

__all__ = ["CartesianLimits", "CartesianTrajectory", "Interpolation", "PhiPolicy", "PhiPolicyKind", "plan_cartesian"]

CHECK_MARGIN = 2e-4  # the dense check's time stretch margin: covers peaks between its 20,000 instants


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
class PathMotion:
    """s(t) section after section, each from rest to rest (:mod:`swivel.trajectories.path_timing`)."""

    timings: tuple[PathTiming, ...]

    @property
    def ends(self) -> FloatArray:
        """Start time of each section [s], plus the end time."""
        return np.concatenate([[0.0], np.cumsum([t.duration for t in self.timings])])

    @property
    def duration(self) -> float:
        return float(self.ends[-1])

    def at(self, times: FloatArray) -> tuple[np.ndarray, FloatArray]:
        """Section index and (s, sd, sdd, sddd) as a (K, 4) array at ``times``."""
        ends = self.ends
        index = np.clip(np.searchsorted(ends, times, side="right") - 1, 0, len(self.timings) - 1)
        motion = np.zeros((times.size, 4))
        for i, timing in enumerate(self.timings):
            rows = index == i
            if rows.any():
                motion[rows] = timing.at(times[rows] - ends[i])
        return index, motion

    def times_at(self, s_targets: FloatArray) -> FloatArray:
        """Instants [s] at which the (monotone) motion passes ``s_targets``."""
        fine = np.linspace(0.0, self.duration, 50_001)
        s_fine = np.maximum.accumulate(self.at(fine)[1][:, 0])
        times = np.interp(s_targets, s_fine, fine)
        for _ in range(3):  # Newton on s(t) = target
            s, sd = self.at(times)[1][:, :2].T
            times = np.clip(
                times - np.where(sd > 1e-12, (s - s_targets) / np.maximum(sd, 1e-12), 0.0), 0, self.duration
            )
        return times


def _path_motion(
    grid: PathGrid,
    hand: list[FloatArray],
    limits: KinematicLimits,
    cartesian: CartesianLimits,
    deadline: Deadline | None,
) -> PathMotion:
    """Each section's near time-optimal s(t) (sequential LPs), stretched until it is inside every limit."""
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
        # Time scaling by k divides each excess (velocity, sqrt of acceleration, cbrt of jerk) by k exactly, at
        # instants scaled with it: one check gives the stretch. Between the checked instants a peak can lie a
        # little higher (at most jerk x half a check step): CHECK_MARGIN more.
        timing = timing.slowed(limit_excess(derivatives, timing, limits, *bounds) * (1 + CHECK_MARGIN))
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
    *,
    deadline: Deadline | None = None,
    max_samples: int | None = None,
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
        deadline: Checked in the planning loops: past it the planning stops with DeadlineExceeded.
        max_samples: Cap on the samples (a TooLargeError past it, before they are computed).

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
    branch, grid = solve_grid(model, path, sections(path, interpolation), policy, reference, deadline)
    report(0.4)
    p1, p2 = hand_derivatives(path, grid)
    check(deadline)
    motion = _path_motion(grid, [p1, p2], limits, cartesian, deadline)
    report(0.5)
    check(deadline)
    times, waypoint_times = _sample_times(path, motion, interpolation, sample_rate, max_samples)
    return sample_path(model, path, grid, branch, motion, p1, times, waypoint_times, limits, report)


def _sample_times(
    path: PosePath, motion: PathMotion, interpolation: Interpolation, sample_rate: float, max_samples: int | None
) -> tuple[FloatArray, FloatArray]:
    """The sample instants (every section end and given pose included) and the instant of each given pose."""
    section_ends = motion.ends
    if interpolation == "linear":
        waypoint_times = section_ends
    else:
        waypoint_times = motion.times_at(path.knots)
        waypoint_times[0], waypoint_times[-1] = 0.0, motion.duration
    times = sample_times(motion.duration, np.union1d(waypoint_times, section_ends), sample_rate, max_samples)
    return times, waypoint_times


def sample_path(
    model: ArmModel,
    path: PosePath,
    grid: PathGrid,
    branch: int,
    motion: PathMotion,
    p1: FloatArray,
    times: FloatArray,
    waypoint_times: FloatArray,
    limits: KinematicLimits,
    report: Callable[[float], None],
) -> CartesianTrajectory:
    """Step (3): the motion sampled at ``times``, every sample solved exactly, checked against the limits."""
    section_count = int(grid.section.max()) + 1
    section_of, values = motion.at(times)
    s, sd, sdd, sddd = values.T
    s = np.clip(s, 0.0, path.length)
    hand_poses = path.at(s)
    # Interpolate along the section each sample belongs to (section ends repeat an s value on the grid).
    phi, speed_along = np.empty(times.size), np.empty(times.size)
    q_guess = np.empty((times.size, model.dof))
    derivatives = [np.empty((times.size, model.dof)) for _ in range(3)]
    for i in range(section_count):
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
        phi=wrap_to_pi(phi),
        hand_poses=hand_poses,
        branch=branch,
        length=path.length,
        hand_speed=speed_along * sd,
    )
