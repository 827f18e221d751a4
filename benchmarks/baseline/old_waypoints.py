"""The waypoint planner before issue 16 (kept for the benchmark's comparison): 7-DOF coordinate descent.

Jerk-limited motion through waypoints, offline: ruckig segments joined at chosen states.

Any motion through the waypoints passes each one with some velocity and acceleration; between two
waypoints the fastest motion given those states is exactly a time-synchronised ruckig segment. So the
time-optimal motion is the best choice of the intermediate states, and each candidate costs only a few
ruckig calls (microseconds each). We start from stop-and-go (every state at rest) and from a heuristic
pass-through velocity, then improve by coordinate descent on each waypoint's velocity and acceleration,
with shrinking steps, accepting a move only if the two adjacent segments get shorter in total.

Each segment may have its own limits (the Cartesian planner's path-speed bounds vary along the path); the
state at a waypoint then respects both neighbours' limits.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.limits import KinematicLimits, check_waypoints
from swivel.trajectories.segments import PositionLimitError, Segment, SegmentPlanner
from swivel.trajectories.waypoints import JointTrajectory, _state_array

# Coordinate-descent step sizes, as fractions of each joint's velocity / acceleration limit.
STEP_FRACTIONS = (0.4, 0.15, 0.05, 0.015)
MAX_PASSES = 3
SEARCH_TIME = 0.5  # [s] the search stops improving after this; the result is valid either way


@dataclass(frozen=True)
class StatePlan:
    """The result of :func:`plan_states`: segments, the chosen waypoint states, the stop-and-go duration."""

    segments: tuple[Segment, ...]
    velocity: FloatArray
    acceleration: FloatArray
    stop_and_go_duration: float

    @property
    def waypoint_times(self) -> FloatArray:
        return np.concatenate([[0.0], np.cumsum([s.duration for s in self.segments])])


class _Search:
    """Total duration of the waypoint states ``velocity``/``acceleration`` (M, dof), segment by segment.

    Segments in ``exact`` are evaluated with exact position extrema (those the fast screen got wrong)."""

    def __init__(
        self,
        planners: Sequence[SegmentPlanner],
        waypoints: FloatArray,
        velocity: FloatArray,
        acceleration: FloatArray,
        exact: set[int] | None = None,
    ):
        self.planners, self.waypoints = planners, waypoints
        self.velocity, self.acceleration = velocity.copy(), acceleration.copy()
        self.exact = set() if exact is None else exact
        limits = [p.limits for p in planners]
        # A waypoint's state must hold in both adjacent segments: the tighter of their limits.
        self.velocity_bound = _neighbour_min([lim.velocity for lim in limits])
        self.acceleration_bound = _neighbour_min([lim.acceleration for lim in limits])
        self.jerk_bound = _neighbour_min([lim.jerk for lim in limits])
        self.durations = np.array([self.segment_duration(i) for i in range(len(waypoints) - 1)])

    def state(self, i: int) -> tuple[FloatArray, FloatArray, FloatArray]:
        return self.waypoints[i], self.velocity[i], self.acceleration[i]

    def segment_duration(self, i: int) -> float:
        return self.planners[i].duration(self.state(i), self.state(i + 1), exact=i in self.exact)

    def holds_velocity(self, i: int, joint: int) -> bool:
        """Whether the state can bring its acceleration to zero without passing the velocity limit (else
        ruckig would need a braking phase, which leaves the limits)."""
        acceleration = self.acceleration[i, joint]
        coast = self.velocity[i, joint] + acceleration * abs(acceleration) / (2 * self.jerk_bound[i, joint])
        return bool(abs(coast) <= self.velocity_bound[i, joint])

    def try_move(self, values: FloatArray, i: int, joint: int, new_value: float) -> bool:
        """Set ``values[i, joint]`` to ``new_value`` if that shortens the two segments around waypoint i."""
        old_value = values[i, joint]
        values[i, joint] = new_value
        if not self.holds_velocity(i, joint):
            values[i, joint] = old_value
            return False
        current = self.durations[i - 1] + self.durations[i] - 1e-12
        before = self.segment_duration(i - 1)
        after = self.segment_duration(i) if before < current else float("inf")  # no gain possible: skip
        if before + after < current:
            self.durations[i - 1], self.durations[i] = before, after
            return True
        values[i, joint] = old_value
        return False


def _neighbour_min(per_segment: list[FloatArray]) -> FloatArray:
    """Per waypoint, the smaller of the two adjacent segments' values (the ends have one neighbour)."""
    values = np.array(per_segment)
    return np.minimum(np.vstack([values[:1], values]), np.vstack([values, values[-1:]]))


def _heuristic_velocity(search: _Search) -> FloatArray:
    """Pass-through velocities: the slower of the two adjacent mean velocities where a joint keeps its
    direction, zero where it turns back (at the first and last waypoint the caller's states apply)."""
    mean = np.diff(search.waypoints, axis=0) / np.maximum(search.durations, 1e-12)[:, None]
    before, after = mean[:-1], mean[1:]
    same_direction = np.sign(before) * np.sign(after) > 0
    speed = np.minimum(np.minimum(np.abs(before), np.abs(after)), search.velocity_bound[1:-1])
    velocity = search.velocity.copy()
    velocity[1:-1] = np.where(same_direction, np.sign(before) * speed, 0.0)
    return velocity


def _descend(
    search: _Search, steps: tuple[float, ...], passes: int, frozen: set[tuple[int, int]], deadline: float
) -> None:
    interior = range(1, len(search.waypoints) - 1)
    dof = search.waypoints.shape[1]
    for fraction in steps:
        for _ in range(passes):
            if time.perf_counter() > deadline:
                return
            improved = False
            for i in interior:
                for values, bounds in (
                    (search.velocity, search.velocity_bound),
                    (search.acceleration, search.acceleration_bound),
                ):
                    for joint in range(dof):
                        if (i, joint) in frozen:
                            continue
                        bound = bounds[i, joint]
                        step = fraction * bound
                        for candidate in (values[i, joint] + step, values[i, joint] - step):
                            if abs(candidate) <= bound and search.try_move(values, i, joint, candidate):
                                improved = True
                                break
            if not improved:
                break


def plan_states(
    planners: Sequence[SegmentPlanner],
    points: FloatArray,
    velocity: FloatArray,
    acceleration: FloatArray,
    optimise: bool = True,
    steps: tuple[float, ...] = STEP_FRACTIONS,
    passes: int = MAX_PASSES,
    search_time: float = SEARCH_TIME,
) -> StatePlan:
    """Segments through ``points`` (M, dof), segment i planned by ``planners[i]``, with the interior states
    searched (the first and last rows of ``velocity``/``acceleration`` are kept).

    The search screens position limits with ruckig's extrema; each resulting segment is checked exactly,
    and a segment that fails is re-searched with exact extrema (its blocked joints first put at rest at its
    interior ends, where no motion leaves the hull of the end positions).

    Raises:
        InvalidInputError: No motion within the limits for the given first/last states.
    """
    deadline = time.perf_counter() + search_time
    search = _Search(planners, points, velocity, acceleration)
    count = points.shape[0]
    if not np.all(np.isfinite(search.durations)):
        segment = int(np.argmax(~np.isfinite(search.durations)))
        raise InvalidInputError(
            f"no jerk-limited motion from waypoint {segment} to {segment + 1} stays inside the position limits "
            "with the given start/target states"
        )
    stop_and_go = float(search.durations.sum())
    frozen: set[tuple[int, int]] = set()
    if optimise and count > 2:
        guess = _Search(planners, points, _heuristic_velocity(search), acceleration)
        if guess.durations.sum() < search.durations.sum():
            search = guess
        _descend(search, steps, passes, frozen, deadline)
    while True:
        segments: list[Segment] = []
        failed: list[tuple[int, list[int]]] = []
        for i in range(count - 1):
            try:
                segments.append(planners[i].segment(search.state(i), search.state(i + 1)))
            except PositionLimitError as error:
                failed.append((i, error.joints))
        if not failed:
            return StatePlan(tuple(segments), search.velocity, search.acceleration, stop_and_go)
        for i, joints in failed:
            if i in search.exact:  # already searched exactly and still outside: rest is the fallback
                ends = [end for end in (i, i + 1) if 0 < end < count - 1]
                if not ends or all((end, j) in frozen for end in ends for j in joints):
                    raise InvalidInputError(
                        f"no jerk-limited motion from waypoint {i} to {i + 1} stays inside the position limits "
                        f"of joints {[j + 1 for j in joints]}"
                    )
                for end in ends:
                    for joint in joints:
                        frozen.add((end, joint))
                        search.velocity[end, joint] = search.acceleration[end, joint] = 0.0
            search.exact.add(i)
        search = _Search(planners, points, search.velocity, search.acceleration, search.exact)
        _descend(search, steps, passes, frozen, deadline)


def plan_waypoints(
    waypoints: object,
    limits: KinematicLimits,
    start_velocity: object = None,
    start_acceleration: object = None,
    target_velocity: object = None,
    target_acceleration: object = None,
    optimise: bool = True,
    search_steps: tuple[float, ...] = STEP_FRACTIONS,
    search_passes: int = MAX_PASSES,
    search_time: float = SEARCH_TIME,
) -> JointTrajectory:
    """The jerk-limited motion through every waypoint, as short as the search finds.

    Args:
        waypoints: Joint configurations [rad], shape (M, dof), M >= 2, each inside the position limits.
        limits: Velocity, acceleration and jerk bounds (and the position bounds).
        start_velocity, start_acceleration: State at the first waypoint [rad/s], [rad/s^2] (default rest).
        target_velocity, target_acceleration: State at the last waypoint (default rest).
        optimise: Choose pass-through states (True) or stop at every waypoint (False).
        search_steps, search_passes: Coordinate-descent step sizes (fractions of each limit) and passes per
            step size; longer searches cost time for (usually small) further gains.
        search_time: Time budget [s] of the search (long waypoint lists stop improving when it is spent).

    Returns:
        The trajectory; it passes every waypoint exactly and never leaves the limits.

    Raises:
        InvalidInputError: Waypoints or states malformed or outside the limits, or no motion within the
            position limits from the given start or to the given target state.
    """
    points = check_waypoints(waypoints, limits)
    dof, count = limits.dof, points.shape[0]
    velocity, acceleration = np.zeros((count, dof)), np.zeros((count, dof))
    velocity[0] = _state_array(start_velocity, dof, "start_velocity", limits.velocity)
    acceleration[0] = _state_array(start_acceleration, dof, "start_acceleration", limits.acceleration)
    velocity[-1] = _state_array(target_velocity, dof, "target_velocity", limits.velocity)
    acceleration[-1] = _state_array(target_acceleration, dof, "target_acceleration", limits.acceleration)
    planner = SegmentPlanner(limits)
    if count == 2:  # point to point: one ruckig motion, nothing to choose (and no search set-up to pay for)
        try:
            segment = planner.segment(
                (points[0], velocity[0], acceleration[0]), (points[1], velocity[1], acceleration[1])
            )
        except PositionLimitError as error:
            raise InvalidInputError(
                f"no jerk-limited motion from waypoint 0 to 1 stays inside the position limits of joints "
                f"{[j + 1 for j in error.joints]} with the given start/target states"
            ) from error
        plan = StatePlan((segment,), velocity, acceleration, segment.duration)
    else:
        plan = plan_states(
            [planner] * (count - 1), points, velocity, acceleration, optimise, search_steps, search_passes, search_time
        )
    return JointTrajectory(
        segments=plan.segments,
        waypoint_times=plan.waypoint_times,
        waypoint_velocity=plan.velocity,
        waypoint_acceleration=plan.acceleration,
        limits=limits,
        stop_and_go_duration=plan.stop_and_go_duration,
    )
