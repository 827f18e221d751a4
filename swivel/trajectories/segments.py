"""Time-optimal jerk-limited state-to-state segments (ruckig), stored as piecewise-constant-jerk profiles.

A segment moves every joint from one state (position, velocity, acceleration) to another in the same
duration (ruckig's time synchronisation). Each joint's motion is seven phases of constant jerk; keeping
those phases as arrays lets a whole trajectory be sampled with numpy instead of one ruckig call per sample.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import ruckig

from swivel.errors import InvalidInputError, SwivelError
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.limits import POSITION_TOLERANCE, KinematicLimits
from swivel.trajectories.sampling_kernel import evaluate_phases, position_range_phases

JERK_PHASES = 7  # ruckig's phases of constant jerk per joint and segment (not the arm's 7 joints)


@dataclass(frozen=True)
class Segment:
    """One synchronised ruckig motion.

    Attributes:
        duration: [s].
        phase_start: Start time of each phase within the segment [s], shape (dof, JERK_PHASES).
        jerk: Jerk of each phase [rad/s^3], shape (dof, JERK_PHASES).
        position, velocity, acceleration: State at the start of each phase, shape (dof, JERK_PHASES).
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
        self._lower = limits.lower - POSITION_TOLERANCE
        self._upper = limits.upper + POSITION_TOLERANCE

    def _calculate(
        self, start: tuple[FloatArray, ...], target: tuple[FloatArray, ...], minimum_duration: float | None = None
    ) -> bool:
        given = self._input
        given.current_position, given.current_velocity, given.current_acceleration = (s.tolist() for s in start)
        given.target_position, given.target_velocity, given.target_acceleration = (s.tolist() for s in target)
        given.minimum_duration = minimum_duration
        try:
            result = self._ruckig.calculate(given, self._trajectory)
        # RuntimeError, RuckigError: target states its limits cannot hold (e.g. |v| > max); ValueError: a result
        # code the bindings do not know (-101, a duration beyond ruckig's range).
        except (RuntimeError, ruckig.RuckigError, ValueError):
            return False
        return result in (ruckig.Result.Working, ruckig.Result.Finished)

    def duration(self, start: tuple[FloatArray, ...], target: tuple[FloatArray, ...], exact: bool = False) -> float:
        """Minimum synchronised duration [s] from ``start`` to ``target`` (each (position, velocity,
        acceleration) arrays), or inf if there is no motion within the limits.

        By default a fast screen for searches, with ruckig's position extrema; ruckig 0.19's extrema can miss
        a turning point inside a zero-jerk phase, so ``exact`` (and :meth:`segment`) use exact extrema."""
        if not self._calculate(start, target):
            return float("inf")
        if exact:
            try:
                return self._extract().duration
            except SwivelError:
                return float("inf")
        for extrema, lo, hi in zip(self._trajectory.position_extrema, self._lower, self._upper, strict=True):
            if extrema.min < lo or extrema.max > hi:
                return float("inf")
        return float(self._trajectory.duration)

    def segment(
        self, start: tuple[FloatArray, ...], target: tuple[FloatArray, ...], minimum_duration: float | None = None
    ) -> Segment:
        """The segment itself (lasting at least ``minimum_duration`` [s] when given).

        Raises:
            InvalidInputError: ruckig finds no motion, or the start state needs a braking phase.
            PositionLimitError: The motion leaves the position limits (``joints`` says which).
        """
        if not self._calculate(start, target, minimum_duration):
            raise InvalidInputError(
                "ruckig finds no jerk-limited motion between these states within these limits (a motion of more"
                " than a few thousand seconds, or limits too extreme for its arithmetic)"
            )
        return self._extract()

    def _extract(self) -> Segment:
        profiles = self._trajectory.profiles[0]
        if any(p.brake.duration > 0 or p.accel.duration > 0 for p in profiles):
            raise InvalidInputError("a start state outside the velocity or acceleration limits needs a braking phase")
        durations = np.array([p.t for p in profiles])
        segment = Segment(
            duration=float(self._trajectory.duration),
            phase_start=np.cumsum(durations, axis=1) - durations,
            jerk=np.array([p.j for p in profiles]),
            position=np.array([p.p[:JERK_PHASES] for p in profiles]),
            velocity=np.array([p.v[:JERK_PHASES] for p in profiles]),
            acceleration=np.array([p.a[:JERK_PHASES] for p in profiles]),
        )
        low, high = position_range(segment, durations, np.array([p.p[JERK_PHASES] for p in profiles]))
        outside = np.flatnonzero((low < self._lower) | (high > self._upper))
        if outside.size:
            raise PositionLimitError(outside.tolist())
        return segment


class PositionLimitError(SwivelError):
    """A segment leaves the position limits of ``joints`` (indices)."""

    def __init__(self, joints: list[int]) -> None:
        super().__init__(f"the motion leaves the position limits of joints {[j + 1 for j in joints]}")
        self.joints = joints


def position_range(segment: Segment, durations: FloatArray, end: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Smallest and largest position of each joint over the segment: phase starts, the ``end`` positions,
    and every turning point (velocity zero) inside a phase. Returns two arrays of shape (dof,)."""
    low, high = np.empty(end.size), np.empty(end.size)
    position_range_phases(
        segment.phase_start,
        durations,
        segment.jerk,
        segment.position,
        segment.velocity,
        segment.acceleration,
        end,
        low,
        high,
    )
    return low, high


def time_scaled(segment: Segment, factor: float) -> Segment:
    """``segment`` slowed down by ``factor`` >= 1: q(t / factor), so velocity / factor, acceleration /
    factor^2, jerk / factor^3 (the same positions, inside the same limits)."""
    return Segment(
        duration=segment.duration * factor,
        phase_start=segment.phase_start * factor,
        jerk=segment.jerk / factor**3,
        position=segment.position,
        velocity=segment.velocity / factor,
        acceleration=segment.acceleration / factor**2,
    )


def evaluate(segment: Segment, times: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Position, velocity, acceleration and jerk of every joint at ``times`` within the segment [s].

    Returns:
        Four arrays of shape (len(times), dof).
    """
    times = np.ascontiguousarray(times, dtype=float)
    shape = (times.size, segment.jerk.shape[0])
    q, qd, qdd, qddd = (np.empty(shape) for _ in range(4))
    evaluate_phases(
        segment.phase_start,
        segment.jerk,
        segment.position,
        segment.velocity,
        segment.acceleration,
        times,
        q,
        qd,
        qdd,
        qddd,
    )
    return q, qd, qdd, qddd
