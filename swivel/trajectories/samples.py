"""Sampling a trajectory at a rate, and the limit check every returned trajectory passes."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError, SwivelError, TooLargeError
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.limits import DERIVATIVE_TOLERANCE, POSITION_TOLERANCE, KinematicLimits
from swivel.trajectories.sampling_kernel import first_violation
from swivel.trajectories.segments import evaluate
from swivel.trajectories.waypoints import JointTrajectory

MAX_SAMPLE_RATE = 10_000.0  # [Hz]
MAX_SAMPLES = 500_000  # per trajectory: beyond this a response would be hundreds of MB
TIME_MERGE = 1e-9  # [s] a grid instant this close to a waypoint instant is that instant


class TrajectoryLimitError(SwivelError):
    """A computed trajectory leaves its limits: a bug, reported rather than returned."""


@dataclass(frozen=True)
class Samples:
    """A trajectory sampled in time.

    Attributes:
        t: Sample times [s], shape (K,); include 0, the duration and every waypoint instant.
        q, qd, qdd, qddd: Joint positions [rad], velocities [rad/s], accelerations [rad/s^2], jerks [rad/s^3],
            shape (K, dof). The jerk is piecewise constant; at a switching instant the value after it is given.
    """

    t: FloatArray
    q: FloatArray
    qd: FloatArray
    qdd: FloatArray
    qddd: FloatArray


def sample_count(duration: float, waypoint_count: int, sample_rate: float) -> int:
    """At most how many samples :func:`sample_times` gives (known before they are computed: the budget)."""
    return int(np.floor(duration * sample_rate + 1e-9)) + 1 + waypoint_count


def sample_times(
    duration: float, waypoint_times: FloatArray, sample_rate: float, max_samples: int | None = None
) -> FloatArray:
    """A uniform grid at ``sample_rate`` [Hz] from 0, plus the duration and every waypoint instant.

    Raises:
        TooLargeError: more than ``max_samples`` samples (checked before any is made).
    """
    if not (np.isfinite(sample_rate) and 0 < sample_rate <= MAX_SAMPLE_RATE):
        raise InvalidInputError(f"sample_rate must be in (0, {MAX_SAMPLE_RATE:g}] Hz, got {sample_rate!r}")
    if not np.isfinite(duration * sample_rate):
        raise InvalidInputError(f"the motion lasts {duration!r} s: the limits are too small for a sampled trajectory")
    count = int(np.floor(duration * sample_rate + 1e-9)) + 1
    if max_samples is not None and count + len(waypoint_times) > max_samples:
        raise TooLargeError("trajectory samples", sample_count(duration, len(waypoint_times), sample_rate), max_samples)
    if count + len(waypoint_times) > MAX_SAMPLES:
        raise InvalidInputError(
            f"{duration:.3f} s at {sample_rate:g} Hz would give {count} samples, more than the cap of "
            f"{MAX_SAMPLES}: lower sample_rate"
        )
    grid = np.arange(count) / sample_rate
    grid = grid[grid < duration - TIME_MERGE]
    marks = np.sort(np.asarray(waypoint_times, dtype=float))
    after = np.clip(np.searchsorted(marks, grid), 0, marks.size - 1)  # the nearest marks are after and after - 1
    gap = np.minimum(np.abs(marks[after] - grid), np.abs(grid - marks[np.maximum(after - 1, 0)]))
    return np.unique(np.concatenate([grid[gap > TIME_MERGE], marks, [duration]]))


def sample_joint_trajectory(trajectory: JointTrajectory, sample_rate: float, max_samples: int | None = None) -> Samples:
    """Positions and derivatives at ``sample_rate`` [Hz], checked against the trajectory's limits; more than
    ``max_samples`` is a TooLargeError before any is computed."""
    times = sample_times(trajectory.duration, trajectory.waypoint_times, sample_rate, max_samples)
    # Sample k belongs to the segment whose start is the last waypoint instant <= t (the end to the last one).
    index = np.clip(
        np.searchsorted(trajectory.waypoint_times, times, side="right") - 1, 0, len(trajectory.segments) - 1
    )
    dof = trajectory.limits.dof
    out = [np.empty((times.size, dof)) for _ in range(4)]
    for i, segment in enumerate(trajectory.segments):
        rows = index == i
        values = evaluate(segment, times[rows] - trajectory.waypoint_times[i])
        for target, value in zip(out, values, strict=True):
            target[rows] = value
    samples = Samples(times, *out)
    check_limits(samples, trajectory.limits)
    return samples


def check_limits(samples: Samples, limits: KinematicLimits) -> None:
    """Raise TrajectoryLimitError if any sample leaves the position, velocity, acceleration or jerk limits
    (beyond POSITION_TOLERANCE [rad] / DERIVATIVE_TOLERANCE relative)."""
    bounds = np.stack([limits.velocity, limits.acceleration, limits.jerk])
    kind, k, joint = first_violation(
        samples.q,
        samples.qd,
        samples.qdd,
        samples.qddd,
        limits.lower,
        limits.upper,
        bounds,
        POSITION_TOLERANCE,
        DERIVATIVE_TOLERANCE,
    )
    if kind == 0:
        raise TrajectoryLimitError("the trajectory has non-finite samples")
    if kind > 0:
        what = ("position", "velocity", "acceleration", "jerk")[kind - 1]
        raise TrajectoryLimitError(
            f"sample at t = {samples.t[k]:.6f} s leaves the {what} limit of joint {joint + 1} ({limits.names[joint]})"
        )
