"""The search for the pass-through states of a multi-waypoint plan, one joint at a time.

A synchronised segment lasts (almost always exactly) as long as its slowest joint needs on its own, so the
search works on a table of one-joint minimum durations T[segment, joint] (one-DOF ruckig calls, several times
cheaper than a seven-DOF call) and only moves the states of the joints that limit a segment next to the
waypoint: the others cannot shorten anything. Segment durations are the row maxima; a move is kept if it
shortens the two segments around its waypoint, or keeps them and shortens the moved joint's own times (which
breaks ties between two limiting joints, where moving either alone gains nothing).
"""

from __future__ import annotations

import time

import numpy as np
import ruckig

from swivel.deadline import Deadline
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.limits import POSITION_TOLERANCE, KinematicLimits
from swivel.trajectories.sampling_kernel import position_range_phases

# Pattern-search steps, as fractions of each joint's velocity / acceleration limit.
FIRST_STEP = 0.25
MIN_STEP = 0.01
GROW, SHRINK = 1.5, 0.3
SEARCH_TIME = 0.5  # [s] the search stops improving after this; the result is valid either way
NEAR_LIMITING = 0.97  # a joint within this fraction of a segment's duration may limit it after a move
TIE = 1e-12  # [s]
_OK = (ruckig.Result.Working, ruckig.Result.Finished)


class JointTimes:
    """One-joint minimum durations (ruckig, one DOF), with the position limits screened by ruckig's extrema."""

    def __init__(self, limits: KinematicLimits) -> None:
        self._ruckig = ruckig.Ruckig(1)
        self._trajectory = ruckig.Trajectory(1)
        self._inputs = []
        for joint in range(limits.dof):
            given = ruckig.InputParameter(1)
            given.max_velocity = [float(limits.velocity[joint])]
            given.max_acceleration = [float(limits.acceleration[joint])]
            given.max_jerk = [float(limits.jerk[joint])]
            self._inputs.append(given)
        self._lower = (limits.lower - POSITION_TOLERANCE).tolist()
        self._upper = (limits.upper + POSITION_TOLERANCE).tolist()

    def __call__(
        self,
        joint: int,
        start: tuple[float, float, float],
        target: tuple[float, float, float],
        at_least: float = 0.0,
        exact: bool = False,
    ) -> float:
        """Minimum duration [s] of ``joint`` from ``start`` to ``target`` ((q, qd, qdd) each) inside its
        limits, inf if none. When the fastest motion leaves the position limits, a motion of ``at_least``
        [s] (the segment's duration by the other joints, which a synchronised segment gives this joint
        anyway) is tried: its duration if it stays inside. ``exact`` checks the positions with the exact
        extrema of every constant-jerk phase instead of ruckig's (which can miss one)."""
        given = self._inputs[joint]
        given.current_position, given.current_velocity, given.current_acceleration = [start[0]], [start[1]], [start[2]]
        given.target_position, given.target_velocity, given.target_acceleration = [target[0]], [target[1]], [target[2]]
        given.minimum_duration = None
        duration = self._inside(joint, exact)
        if duration is None and at_least > 0:
            given.minimum_duration = at_least
            duration = self._inside(joint, exact)
        return float("inf") if duration is None else duration

    def _inside(self, joint: int, exact: bool) -> float | None:
        try:
            if self._ruckig.calculate(self._inputs[joint], self._trajectory) not in _OK:
                return None
        except (RuntimeError, ruckig.RuckigError, ValueError):  # states its limits cannot hold, out-of-range results
            return None
        if exact:
            low, high = self._exact_range()
        else:
            extrema = self._trajectory.position_extrema[0]
            low, high = extrema.min, extrema.max
        if low < self._lower[joint] or high > self._upper[joint]:
            return None
        return float(self._trajectory.duration)

    def _exact_range(self) -> tuple[float, float]:
        profile = self._trajectory.profiles[0][0]
        if profile.brake.duration > 0 or profile.accel.duration > 0:
            return float("inf"), float("inf")  # a braking phase: outside the limits (as segments.py treats it)
        durations = np.array([profile.t])
        low, high = np.empty(1), np.empty(1)
        phases = (np.array([profile.p[:7]]), np.array([profile.v[:7]]), np.array([profile.a[:7]]))
        start = np.cumsum(durations, axis=1) - durations
        position_range_phases(start, durations, np.array([profile.j]), *phases, np.array([profile.p[7]]), low, high)
        return float(low[0]), float(high[0])


class StateSearch:
    """Waypoint states (M, dof) and their one-joint duration table, kept as Python lists: the search makes
    hundreds of scalar moves, where numpy's per-call overhead would cost more than ruckig."""

    def __init__(
        self,
        times: JointTimes,
        limits: KinematicLimits,
        points: FloatArray,
        velocity: FloatArray,
        acceleration: FloatArray,
        exact: set[int] | None = None,
    ) -> None:
        self.times, self.limits, self.points = times, limits, points
        self.exact = set() if exact is None else exact  # segments evaluated with exact position extrema
        self.states = [points.T.tolist(), velocity.T.tolist(), acceleration.T.tolist()]  # [kind][joint][waypoint]
        self.bounds = [limits.velocity.tolist(), limits.acceleration.tolist()]
        self.jerk = limits.jerk.tolist()
        dof = limits.dof
        self.table = [[self.joint_time(i, j) for j in range(dof)] for i in range(len(points) - 1)]
        for i, row in enumerate(self.table):  # joints feasible only at the others' duration
            for j in range(dof):
                if row[j] == float("inf"):
                    row[j] = self.joint_time(i, j, max(row[:j] + row[j + 1 :]))

    @property
    def velocity(self) -> FloatArray:
        return np.array(self.states[1]).T

    @property
    def acceleration(self) -> FloatArray:
        return np.array(self.states[2]).T

    @property
    def durations(self) -> FloatArray:
        return np.array([max(row) for row in self.table])

    def joint_time(self, i: int, joint: int, at_least: float = 0.0) -> float:
        """Joint ``joint``'s time over segment i with the current states (see :class:`JointTimes`)."""
        q, v, a = (kind[joint] for kind in self.states)
        return self.times(joint, (q[i], v[i], a[i]), (q[i + 1], v[i + 1], a[i + 1]), at_least, i in self.exact)

    def holds_velocity(self, i: int, joint: int) -> bool:
        """Whether the state can bring its acceleration to zero without passing the velocity limit (else
        ruckig would need a braking phase, which leaves the limits)."""
        acceleration = self.states[2][joint][i]
        coast = self.states[1][joint][i] + acceleration * abs(acceleration) / (2 * self.jerk[joint])
        return bool(abs(coast) <= self.bounds[0][joint])

    def try_move(self, kind: int, i: int, joint: int, new_value: float) -> bool:
        """Set the velocity (``kind`` 1) or acceleration (2) of ``joint`` at interior waypoint i to
        ``new_value`` if that shortens the two segments around it (or keeps them and shortens the joint's own
        times)."""
        values = self.states[kind][joint]
        old_value = values[i]
        values[i] = new_value
        if not self.holds_velocity(i, joint):
            values[i] = old_value
            return False
        first, second = self.table[i - 1], self.table[i]
        others = (max(first[:joint] + first[joint + 1 :]), max(second[:joint] + second[joint + 1 :]))
        before, after = self.joint_time(i - 1, joint, others[0]), float("inf")
        if before != float("inf"):
            after = self.joint_time(i, joint, others[1])
        old_total = max(first) + max(second)
        new_total = max(others[0], before) + max(others[1], after)
        if new_total < old_total - TIE or (
            new_total <= old_total + TIE and first[joint] + second[joint] - before - after > TIE
        ):
            first[joint], second[joint] = before, after
            return True
        values[i] = old_value
        return False

    def freeze(self, i: int, joint: int) -> None:
        """Put ``joint`` at rest at waypoint i (the table is rebuilt by a new search)."""
        self.states[1][joint][i] = self.states[2][joint][i] = 0.0

    def candidates(self, i: int) -> list[int]:
        """Joints that limit (or nearly limit) one of the two segments around interior waypoint i."""
        first, second = self.table[i - 1], self.table[i]
        low_first, low_second = NEAR_LIMITING * max(first), NEAR_LIMITING * max(second)
        return [j for j in range(len(first)) if first[j] >= low_first or second[j] >= low_second]


def heuristic_velocity(search: StateSearch) -> FloatArray:
    """Pass-through velocities: the slower of the two adjacent mean velocities where a joint keeps its
    direction, zero where it turns back (at the first and last waypoint the caller's states apply)."""
    mean = np.diff(search.points, axis=0) / np.maximum(search.durations, 1e-12)[:, None]
    before, after = mean[:-1], mean[1:]
    same_direction = np.sign(before) * np.sign(after) > 0
    speed = np.minimum(np.minimum(np.abs(before), np.abs(after)), search.limits.velocity)
    velocity = search.velocity
    velocity[1:-1] = np.where(same_direction, np.sign(before) * speed, 0.0)
    return velocity


def descend(
    search: StateSearch,
    frozen: set[tuple[int, int]],
    search_time: float = SEARCH_TIME,
    deadline: Deadline | None = None,
) -> None:
    """Pattern search on the limiting joints' interior states: each variable has its own step (a fraction
    of its limit), grown after a success (in the same direction first) and cut after a failure both ways,
    until every candidate's step is below MIN_STEP."""
    stop = time.perf_counter() + search_time
    steps: dict[tuple[int, int, int], float] = {}
    while True:
        active = False
        for i in range(1, len(search.points) - 1):
            if deadline is not None:  # per waypoint: one pass over 1000 waypoints takes seconds
                deadline.check()
            if time.perf_counter() > stop:
                return
            for joint in search.candidates(i):
                if (i, joint) in frozen:
                    continue
                for kind in (1, 2):
                    key = (kind, i, joint)
                    step = steps.get(key, FIRST_STEP)
                    if abs(step) < MIN_STEP:
                        continue
                    active = True
                    bound = search.bounds[kind - 1][joint]
                    value = search.states[kind][joint][i]
                    for signed in (step, -step):
                        candidate = value + signed * bound
                        if abs(candidate) <= bound and search.try_move(kind, i, joint, candidate):
                            steps[key] = signed * GROW
                            break
                    else:
                        steps[key] = step * SHRINK
        if not active:
            return
