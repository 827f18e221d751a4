"""Time-optimal jerk-limited state-to-state segments (ruckig), stored as piecewise-constant-jerk profiles.

A segment moves every joint from one state (position, velocity, acceleration) to another in the same
duration (ruckig's time synchronisation). Each joint's motion is seven phases of constant jerk; keeping
those phases as arrays lets a whole trajectory be sampled with numpy instead of one ruckig call per sample.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import ruckig

from swivel.errors import SwivelError
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.limits import POSITION_TOLERANCE, KinematicLimits


@dataclass(frozen=True)
class Segment:
    """One synchronised ruckig motion.

    Attributes:
        duration: [s].
        phase_start: Start time of each phase within the segment [s], shape (dof, 7).
        jerk: Jerk of each phase [rad/s^3], shape (dof, 7).
        position, velocity, acceleration: State at the start of each phase, shape (dof, 7).
    """

    duration: float
    phase_start: FloatArray
    jerk: FloatArray
    position: FloatArray
    velocity: FloatArray
    acceleration: FloatArray


class SegmentPlanner:
    """Computes segments for one set of limits; holds ruckig's reusable input/output buffers."""

    def __init__(self, limits: KinematicLimits) -> None:
        self.limits = limits
        self._ruckig = ruckig.Ruckig(limits.dof)
        self._input = ruckig.InputParameter(limits.dof)
        self._input.max_velocity = limits.velocity.tolist()
        self._input.max_acceleration = limits.acceleration.tolist()
        self._input.max_jerk = limits.jerk.tolist()
        self._trajectory = ruckig.Trajectory(limits.dof)
        self._lower = (limits.lower - POSITION_TOLERANCE).tolist()
        self._upper = (limits.upper + POSITION_TOLERANCE).tolist()

    def _calculate(self, start: tuple[FloatArray, ...], target: tuple[FloatArray, ...]) -> bool:
        given = self._input
        given.current_position, given.current_velocity, given.current_acceleration = (s.tolist() for s in start)
        given.target_position, given.target_velocity, given.target_acceleration = (s.tolist() for s in target)
        try:
            result = self._ruckig.calculate(given, self._trajectory)
        except (
            RuntimeError,
            ruckig.RuckigError,
        ):  # ruckig raises for target states its limits cannot hold (e.g. |v| > max)
            return False
        return result in (ruckig.Result.Working, ruckig.Result.Finished)

    def _inside_positions(self) -> bool:
        # Our own extrema: ruckig 0.19's position_extrema misses a turning point inside a zero-jerk phase.
        for profile, lo, hi in zip(self._trajectory.profiles[0], self._lower, self._upper, strict=True):
            low, high = _position_range(profile.t, profile.j, profile.p, profile.v, profile.a)
            if low < lo or high > hi:
                return False
        return True

    def duration(self, start: tuple[FloatArray, ...], target: tuple[FloatArray, ...]) -> float:
        """Minimum synchronised duration [s] from ``start`` to ``target`` (each (position, velocity,
        acceleration) arrays), or inf if no motion within the limits exists (position limits included)."""
        if not self._calculate(start, target) or not self._inside_positions():
            return float("inf")
        return float(self._trajectory.duration)

    def segment(self, start: tuple[FloatArray, ...], target: tuple[FloatArray, ...]) -> Segment:
        """The segment itself; raises SwivelError if :meth:`duration` would be inf."""
        if not self._calculate(start, target) or not self._inside_positions():
            raise SwivelError("no jerk-limited motion between these states stays inside the limits")
        profiles = self._trajectory.profiles[0]
        if any(p.brake.duration > 0 or p.accel.duration > 0 for p in profiles):
            raise SwivelError("a start state outside the velocity or acceleration limits needs a braking phase")
        durations = np.array([p.t for p in profiles])
        return Segment(
            duration=float(self._trajectory.duration),
            phase_start=np.cumsum(durations, axis=1) - durations,
            jerk=np.array([p.j for p in profiles]),
            position=np.array([p.p[:7] for p in profiles]),
            velocity=np.array([p.v[:7] for p in profiles]),
            acceleration=np.array([p.a[:7] for p in profiles]),
        )


def _position_range(
    durations: list[float], jerks: list[float], p: list[float], v: list[float], a: list[float]
) -> tuple[float, float]:
    """Smallest and largest position of one joint's seven-phase profile: the phase ends and every
    turning point (velocity zero) inside a phase."""
    low, high = min(p), max(p)
    for k in range(7):
        duration, j, v0, a0 = durations[k], jerks[k], v[k], a[k]
        if duration <= 0:
            continue
        if j == 0.0:
            roots = [-v0 / a0] if a0 != 0.0 else []
        else:  # v0 + a0 tau + j tau^2 / 2 = 0
            disc = a0 * a0 - 2.0 * j * v0
            if disc < 0:
                continue
            root = disc**0.5
            roots = [(-a0 - root) / j, (-a0 + root) / j]
        for tau in roots:
            if 0.0 < tau < duration:
                value = p[k] + tau * (v0 + tau * (a0 / 2.0 + tau * j / 6.0))
                low, high = min(low, value), max(high, value)
    return low, high


def evaluate(segment: Segment, times: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Position, velocity, acceleration and jerk of every joint at ``times`` within the segment [s].

    Returns:
        Four arrays of shape (len(times), dof).
    """
    dof = segment.jerk.shape[0]
    rows = np.arange(dof)[None, :]
    phase = np.empty((times.size, dof), dtype=np.int64)
    for joint in range(dof):  # phases of zero duration share a start time; searchsorted takes the last one
        phase[:, joint] = np.searchsorted(segment.phase_start[joint], times, side="right") - 1
    phase = np.clip(phase, 0, 6)
    tau = times[:, None] - segment.phase_start[rows, phase]
    j = segment.jerk[rows, phase]
    a0, v0, p0 = segment.acceleration[rows, phase], segment.velocity[rows, phase], segment.position[rows, phase]
    acceleration = a0 + j * tau
    velocity = v0 + a0 * tau + j * tau**2 / 2
    position = p0 + v0 * tau + a0 * tau**2 / 2 + j * tau**3 / 6
    return position, velocity, acceleration, j
