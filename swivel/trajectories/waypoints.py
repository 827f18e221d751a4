"""Jerk-limited motion through waypoints, offline: ruckig segments joined at chosen states.

Any motion through the waypoints passes each one with some velocity and acceleration; between two
waypoints the fastest motion given those states is exactly a time-synchronised ruckig segment. So the
time-optimal motion is the best choice of the intermediate states (searched in
:mod:`swivel.trajectories.waypoint_search`, from stop-and-go and a direction-keeping heuristic). A requested
``duration`` longer than the minimum is met by stretching the fastest plan in time.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from swivel.deadline import Deadline
from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.limits import KinematicLimits, check_waypoints
from swivel.trajectories.segments import PositionLimitError, Segment, SegmentPlanner, time_scaled
from swivel.trajectories.waypoint_search import SEARCH_TIME, JointTimes, StateSearch, descend, heuristic_velocity

HEURISTIC_ROUNDS = 1
DURATION_TOLERANCE = 1e-9  # [s] a requested duration this close to the minimum is the minimum


@dataclass(frozen=True)
class JointTrajectory:
    """A jerk-limited joint motion through waypoints.

    Attributes:
        segments: One per pair of consecutive waypoints.
        waypoint_times: Time [s] at which each waypoint is reached, starting at 0.
        waypoint_velocity, waypoint_acceleration: The state at each waypoint [rad/s], [rad/s^2], (M, dof).
        limits: The limits it was planned (and checked) against.
        stop_and_go_duration: Duration [s] of stopping at every waypoint, for comparison.
        minimum_duration: Duration [s] of the fastest plan found (the duration unless one was requested).
    """

    segments: tuple[Segment, ...]
    waypoint_times: FloatArray
    waypoint_velocity: FloatArray
    waypoint_acceleration: FloatArray
    limits: KinematicLimits
    stop_and_go_duration: float = field(default=float("nan"))
    minimum_duration: float = field(default=float("nan"))

    @property
    def duration(self) -> float:
        return float(self.waypoint_times[-1])


@dataclass(frozen=True)
class StatePlan:
    """The result of :func:`plan_states`: segments, the chosen waypoint states, the stop-and-go duration."""

    segments: tuple[Segment, ...]
    points: FloatArray
    velocity: FloatArray
    acceleration: FloatArray
    stop_and_go_duration: float

    @property
    def waypoint_times(self) -> FloatArray:
        return np.concatenate([[0.0], np.cumsum([s.duration for s in self.segments])])


def _state_array(value: object, dof: int, what: str, bound: FloatArray) -> FloatArray:
    if value is None:
        return np.zeros(dof)
    array = np.asarray(value, dtype=float)
    if array.shape != (dof,) or not np.all(np.isfinite(array)):
        raise InvalidInputError(f"{what} must have {dof} finite values, got shape {array.shape}")
    if np.any(np.abs(array) > bound):
        joint = int(np.argmax(np.abs(array) > bound))
        raise InvalidInputError(f"{what}[{joint}] = {array[joint]:.6g} exceeds its limit {bound[joint]:.6g}")
    return array


def _stuck(i: int, joints: list[int]) -> InvalidInputError:
    return InvalidInputError(
        f"no jerk-limited motion from waypoint {i} to {i + 1} stays inside the position limits of joints "
        f"{[j + 1 for j in joints]} with the given start/target states"
    )


def plan_states(
    limits: KinematicLimits,
    points: FloatArray,
    velocity: FloatArray,
    acceleration: FloatArray,
    optimise: bool = True,
    search_time: float = SEARCH_TIME,
    deadline: Deadline | None = None,
) -> StatePlan:
    """Segments through ``points`` (M, dof) with the interior states searched (the first and last rows of
    ``velocity``/``acceleration`` are kept).

    The search screens position limits with ruckig's extrema; each resulting segment is checked exactly. A
    segment that fails is searched again with exact extrema (ruckig 0.19's can miss a turning point inside a
    zero-jerk phase); if it still fails, its blocked joints are put at rest at its interior ends (where no
    motion leaves the hull of the end positions) and the search repeated.

    Raises:
        InvalidInputError: No motion within the limits for the given first/last states.
        DeadlineExceeded: ``deadline`` expired.
    """
    times, planner = JointTimes(limits), SegmentPlanner(limits)
    count = points.shape[0]
    exact: set[int] = set()
    search = StateSearch(times, limits, points, velocity, acceleration, exact)
    if not np.all(np.isfinite(search.table)):
        i, joint = np.argwhere(~np.isfinite(search.table))[0]
        raise _stuck(int(i), [int(joint)])
    stop_and_go = float(search.durations.sum())
    frozen: set[tuple[int, int]] = set()
    if optimise and count > 2:
        for _ in range(HEURISTIC_ROUNDS):  # the heuristic from the best durations so far
            guess = StateSearch(times, limits, points, heuristic_velocity(search), acceleration, exact)
            if guess.durations.sum() < search.durations.sum():
                search = guess
        descend(search, frozen, search_time=search_time, deadline=deadline)
    while True:
        segments: list[Segment] = []
        failed: list[tuple[int, list[int]]] = []
        velocity, acceleration = search.velocity, search.acceleration  # built once: each is (M, dof) from lists
        for i in range(count - 1):
            state = (points[i], velocity[i], acceleration[i])
            target = (points[i + 1], velocity[i + 1], acceleration[i + 1])
            try:
                segments.append(planner.segment(state, target))
            except PositionLimitError as error:
                failed.append((i, error.joints))
        if not failed:
            return StatePlan(tuple(segments), points, search.velocity, search.acceleration, stop_and_go)
        for i, joints in failed:
            if i not in exact:
                exact.add(i)
                continue
            ends = [end for end in (i, i + 1) if 0 < end < count - 1]
            if not ends or all((end, j) in frozen for end in ends for j in joints):
                raise _stuck(i, joints)
            for end in ends:
                for joint in joints:
                    frozen.add((end, joint))
                    search.freeze(end, joint)
        search = StateSearch(times, limits, points, search.velocity, search.acceleration, exact)
        descend(search, frozen, search_time=search_time, deadline=deadline)


def stretch(plan: StatePlan, limits: KinematicLimits, duration: float) -> StatePlan:
    """``plan`` slowed down to last ``duration`` [s]: every interior state and segment scaled in time by
    k = duration / minimum (velocities / k, accelerations / k^2, jerks / k^3: the same path, inside the
    limits); a first or last segment whose given end state is not at rest is replanned by ruckig with that
    segment's scaled duration as its minimum duration.

    Raises:
        InvalidInputError: ``duration`` is shorter than the plan's, or cannot be met exactly.
    """
    minimum = float(plan.waypoint_times[-1])
    if not (np.isfinite(duration) and duration > 0):
        raise InvalidInputError(f"duration must be positive and finite, got {duration!r}")
    if duration < minimum - DURATION_TOLERANCE:
        raise InvalidInputError(
            f"duration {duration:.6g} s is shorter than the minimum {minimum:.6g} s for these waypoints and limits"
        )
    if duration <= minimum:
        return plan
    if minimum <= 0:
        raise InvalidInputError("the waypoints do not move the arm: there is no motion to stretch to a duration")
    factor = duration / minimum
    velocity, acceleration = plan.velocity / factor, plan.acceleration / factor**2
    velocity[[0, -1]], acceleration[[0, -1]] = plan.velocity[[0, -1]], plan.acceleration[[0, -1]]
    at_rest = np.asarray(~(plan.velocity.any(axis=1) | plan.acceleration.any(axis=1)), dtype=bool)
    at_rest[1:-1] = True  # interior states are scaled with their segments
    planner = SegmentPlanner(limits)
    segments = []
    for i, segment in enumerate(plan.segments):
        if at_rest[i] and at_rest[i + 1]:
            segments.append(time_scaled(segment, factor))
            continue
        target = factor * segment.duration
        try:
            replanned = planner.segment(
                (plan.points[i], velocity[i], acceleration[i]),
                (plan.points[i + 1], velocity[i + 1], acceleration[i + 1]),
                minimum_duration=target,
            )
        except (PositionLimitError, InvalidInputError):
            replanned = None
        if replanned is None or abs(replanned.duration - target) > DURATION_TOLERANCE:
            raise InvalidInputError(
                f"duration {duration:.6g} s cannot be met exactly with the given start/target states (segment {i} "
                "cannot be stretched to its share); at rest at both ends every duration above the minimum can"
            )
        segments.append(replanned)
    return StatePlan(tuple(segments), plan.points, velocity, acceleration, plan.stop_and_go_duration)


def plan_waypoints(
    waypoints: object,
    limits: KinematicLimits,
    start_velocity: object = None,
    start_acceleration: object = None,
    target_velocity: object = None,
    target_acceleration: object = None,
    optimise: bool = True,
    duration: float | None = None,
    search_time: float = SEARCH_TIME,
    deadline: Deadline | None = None,
) -> JointTrajectory:
    """The jerk-limited motion through every waypoint, as short as the search finds (or ``duration`` long).

    Args:
        waypoints: Joint configurations [rad], shape (M, dof), M >= 2, each inside the position limits.
        limits: Velocity, acceleration and jerk bounds (and the position bounds).
        start_velocity, start_acceleration: State at the first waypoint [rad/s], [rad/s^2] (default rest).
        target_velocity, target_acceleration: State at the last waypoint (default rest).
        optimise: Choose pass-through states (True) or stop at every waypoint (False).
        duration: Total time [s] to take, at least the minimum: the fastest plan stretched in time.
        search_time: Time budget [s] of the search (long waypoint lists stop improving when it is spent).
        deadline: Checked in the search loops; DeadlineExceeded when it expires.

    Returns:
        The trajectory; it passes every waypoint exactly and never leaves the limits.

    Raises:
        InvalidInputError: Waypoints or states malformed or outside the limits, no motion within the
            position limits from the given start or to the given target state, or ``duration`` shorter
            than the minimum (the message gives the minimum).
    """
    points = check_waypoints(waypoints, limits)
    dof, count = limits.dof, points.shape[0]
    velocity, acceleration = np.zeros((count, dof)), np.zeros((count, dof))
    velocity[0] = _state_array(start_velocity, dof, "start_velocity", limits.velocity)
    acceleration[0] = _state_array(start_acceleration, dof, "start_acceleration", limits.acceleration)
    velocity[-1] = _state_array(target_velocity, dof, "target_velocity", limits.velocity)
    acceleration[-1] = _state_array(target_acceleration, dof, "target_acceleration", limits.acceleration)
    if count == 2:  # point to point: one ruckig motion, nothing to choose (and no search set-up to pay for)
        try:
            segment = SegmentPlanner(limits).segment(
                (points[0], velocity[0], acceleration[0]), (points[1], velocity[1], acceleration[1])
            )
        except PositionLimitError as error:
            raise _stuck(0, error.joints) from error
        plan = StatePlan((segment,), points, velocity, acceleration, segment.duration)
    else:
        plan = plan_states(limits, points, velocity, acceleration, optimise, search_time, deadline)
    minimum = float(plan.waypoint_times[-1])
    if duration is not None:
        plan = stretch(plan, limits, duration)
    return JointTrajectory(
        segments=plan.segments,
        waypoint_times=plan.waypoint_times,
        waypoint_velocity=plan.velocity,
        waypoint_acceleration=plan.acceleration,
        limits=limits,
        stop_and_go_duration=plan.stop_and_go_duration,
        minimum_duration=minimum,
    )
