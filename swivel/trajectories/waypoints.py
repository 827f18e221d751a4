"""Jerk-limited motion through joint-space waypoints, offline: ruckig segments joined at chosen states.

Any motion through the waypoints passes each one with some velocity and acceleration; between two
waypoints the fastest motion given those states is exactly a time-synchronised ruckig segment. So the
time-optimal motion is the best choice of the intermediate states, and each candidate costs only a few
ruckig calls (microseconds each). We start from stop-and-go (every state at rest) and from a heuristic
pass-through velocity, then improve by coordinate descent on each waypoint's velocity and acceleration,
with shrinking steps, accepting a move only if the two adjacent segments get shorter in total.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.limits import KinematicLimits, check_waypoints
from swivel.trajectories.segments import PositionLimitError, Segment, SegmentPlanner

# Coordinate-descent step sizes, as fractions of each joint's velocity / acceleration limit.
STEP_FRACTIONS = (0.4, 0.2, 0.1, 0.05, 0.025, 0.0125)
MAX_PASSES = 4


@dataclass(frozen=True)
class JointTrajectory:
    """A jerk-limited joint motion through waypoints.

    Attributes:
        segments: One per pair of consecutive waypoints.
        waypoint_times: Time [s] at which each waypoint is reached, starting at 0.
        waypoint_velocity, waypoint_acceleration: The state at each waypoint [rad/s], [rad/s^2], (M, dof).
        limits: The limits it was planned (and checked) against.
        stop_and_go_duration: Duration [s] of stopping at every waypoint, for comparison.
    """

    segments: tuple[Segment, ...]
    waypoint_times: FloatArray
    waypoint_velocity: FloatArray
    waypoint_acceleration: FloatArray
    limits: KinematicLimits
    stop_and_go_duration: float = field(default=float("nan"))

    @property
    def duration(self) -> float:
        return float(self.waypoint_times[-1])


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


def _heuristic_velocity(waypoints: FloatArray, durations: FloatArray, limits: KinematicLimits) -> FloatArray:
    """Pass-through velocities: the slower of the two adjacent mean velocities where a joint keeps its
    direction, zero where it turns back (at the first and last waypoint the caller's states apply)."""
    steps = np.diff(waypoints, axis=0)
    mean = steps / np.maximum(durations, 1e-12)[:, None]
    before, after = mean[:-1], mean[1:]
    same_direction = np.sign(before) * np.sign(after) > 0
    speed = np.minimum(np.abs(before), np.abs(after))
    velocity = np.zeros_like(waypoints)
    velocity[1:-1] = np.where(same_direction, np.sign(before) * np.minimum(speed, limits.velocity), 0.0)
    return velocity


def _holds_velocity(velocity: float, acceleration: float, limits: KinematicLimits, joint: int) -> bool:
    """Whether the state can bring its acceleration to zero without passing the velocity limit (else ruckig
    would need a braking phase, which leaves the limits)."""
    coast = velocity + acceleration * abs(acceleration) / (2 * limits.jerk[joint])
    return bool(abs(coast) <= limits.velocity[joint])


class _Search:
    """Total duration of the waypoint states ``velocity``/``acceleration`` (M, dof), segment by segment."""

    def __init__(self, planner: SegmentPlanner, waypoints: FloatArray, velocity: FloatArray, acceleration: FloatArray):
        self.planner, self.waypoints = planner, waypoints
        self.velocity, self.acceleration = velocity.copy(), acceleration.copy()
        self.durations = np.array([self._segment_duration(i) for i in range(len(waypoints) - 1)])

    def _state(self, i: int) -> tuple[FloatArray, FloatArray, FloatArray]:
        return self.waypoints[i], self.velocity[i], self.acceleration[i]

    def _segment_duration(self, i: int) -> float:
        return self.planner.duration(self._state(i), self._state(i + 1))

    def try_move(self, values: FloatArray, i: int, joint: int, new_value: float) -> bool:
        """Set ``values[i, joint]`` to ``new_value`` if that shortens the two segments around waypoint i."""
        old_value = values[i, joint]
        values[i, joint] = new_value
        if not _holds_velocity(self.velocity[i, joint], self.acceleration[i, joint], self.planner.limits, joint):
            values[i, joint] = old_value
            return False
        before, after = self._segment_duration(i - 1), self._segment_duration(i)
        if before + after < self.durations[i - 1] + self.durations[i] - 1e-12:
            self.durations[i - 1], self.durations[i] = before, after
            return True
        values[i, joint] = old_value
        return False


def _descend(
    search: _Search, limits: KinematicLimits, steps: tuple[float, ...], passes: int, frozen: set[tuple[int, int]]
) -> None:
    interior = range(1, len(search.waypoints) - 1)
    for fraction in steps:
        for _ in range(passes):
            improved = False
            for i in interior:
                for values, bound in ((search.velocity, limits.velocity), (search.acceleration, limits.acceleration)):
                    for joint in range(limits.dof):
                        if (i, joint) in frozen:
                            continue
                        step = fraction * bound[joint]
                        for candidate in (values[i, joint] + step, values[i, joint] - step):
                            if abs(candidate) <= bound[joint] and search.try_move(values, i, joint, candidate):
                                improved = True
                                break
            if not improved:
                break


def _exact_segment(
    planner: SegmentPlanner, points: FloatArray, velocity: FloatArray, acceleration: FloatArray, i: int
) -> Segment:
    try:
        return planner.segment(
            (points[i], velocity[i], acceleration[i]), (points[i + 1], velocity[i + 1], acceleration[i + 1])
        )
    except PositionLimitError as error:
        raise InvalidInputError(
            f"no jerk-limited motion from waypoint {i} to {i + 1} stays inside the position limits of joints "
            f"{[j + 1 for j in error.joints]} with the given start/target states"
        ) from error


def _search_states(
    planner: SegmentPlanner,
    points: FloatArray,
    velocity: FloatArray,
    acceleration: FloatArray,
    optimise: bool,
    steps: tuple[float, ...],
    passes: int,
) -> tuple[tuple[Segment, ...], float, FloatArray, FloatArray]:
    """Segments through the waypoints with searched pass-through states, the stop-and-go duration, and the
    chosen states. A joint whose segment leaves the position limits (found by the exact check, which the
    fast screen of the search may miss) is frozen at rest at that segment's interior ends and the search
    resumed; at rest at both ends no motion leaves the hull of its end positions."""
    limits = planner.limits
    search = _Search(planner, points, velocity, acceleration)
    if not np.all(np.isfinite(search.durations)):
        segment = int(np.argmax(~np.isfinite(search.durations)))
        raise InvalidInputError(
            f"no jerk-limited motion from waypoint {segment} to {segment + 1} stays inside the position limits "
            "with the given start/target states"
        )
    stop_and_go = float(search.durations.sum())
    frozen: set[tuple[int, int]] = set()
    if optimise:
        heuristic = velocity.copy()
        heuristic[1:-1] = _heuristic_velocity(points, search.durations, limits)[1:-1]
        guess = _Search(planner, points, heuristic, acceleration)
        if guess.durations.sum() < search.durations.sum():
            search = guess
        _descend(search, limits, steps[-2:], passes, frozen)
    count = points.shape[0]
    while True:
        segments, blocked = [], []
        for i in range(count - 1):
            try:
                segments.append(planner.segment(search._state(i), search._state(i + 1)))
            except PositionLimitError as error:
                ends = [(end, joint) for end in (i, i + 1) if 0 < end < count - 1 for joint in error.joints]
                if not ends:  # both ends are the caller's start/target states
                    raise InvalidInputError(
                        f"no jerk-limited motion from waypoint {i} to {i + 1} stays inside the position limits "
                        f"of joints {[j + 1 for j in error.joints]} with the given start/target states"
                    ) from error
                blocked += ends
        if not blocked:
            return tuple(segments), stop_and_go, search.velocity, search.acceleration
        if set(blocked) <= frozen:
            raise InvalidInputError("no jerk-limited motion through these waypoints stays inside the position limits")
        for end, joint in blocked:
            frozen.add((end, joint))
            search.velocity[end, joint] = search.acceleration[end, joint] = 0.0
        search = _Search(planner, points, search.velocity, search.acceleration)
        _descend(search, limits, steps[-2:], passes, frozen)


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
    if count == 2:  # point to point: one ruckig motion, nothing to choose
        segments: tuple[Segment, ...] = (_exact_segment(planner, points, velocity, acceleration, 0),)
        stop_and_go = segments[0].duration
    else:
        segments, stop_and_go, velocity, acceleration = _search_states(
            planner, points, velocity, acceleration, optimise, search_steps, search_passes
        )
    times = np.concatenate([[0.0], np.cumsum([s.duration for s in segments])])
    return JointTrajectory(
        segments=segments,
        waypoint_times=times,
        waypoint_velocity=velocity,
        waypoint_acceleration=acceleration,
        limits=limits,
        stop_and_go_duration=stop_and_go,
    )
