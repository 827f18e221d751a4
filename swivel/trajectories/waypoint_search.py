"""The search for the pass-through states of a multi-waypoint plan, one joint at a time.

A synchronised segment lasts (almost always exactly) as long as its slowest joint needs on its own, so the
search works on a table of one-joint minimum durations T[segment, joint] (one-DOF ruckig calls, several times
cheaper than a seven-DOF call) and only moves the states of the joints that limit a segment next to the
waypoint: the others cannot shorten anything. Segment durations are the row maxima; a move is kept if it
shortens the two segments around its waypoint, or keeps them and shortens the moved joint's own times (which
breaks ties between two limiting joints, where moving either alone gains nothing).
"""

from __future__ import annotations

import math
import time

import numpy as np
import ruckig

from swivel.deadline import Deadline
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.limits import POSITION_TOLERANCE, KinematicLimits
from swivel.trajectories.segments import JERK_PHASES

# Pattern-search steps, as fractions of each joint's velocity / acceleration limit. Chosen on the benchmark's
# random iiwa14 problems for ruckig calls against the duration (benchmarks/trajectories.py): a finer MIN_STEP
# (0.01) or slower SHRINK (0.3) cost ~45% more calls for under 0.1% of duration (median).
FIRST_STEP = 0.25
MIN_STEP = 0.02
GROW, SHRINK = 1.5, 0.25
SEARCH_TIME = 0.5  # [s] the search stops improving after this; the result is valid either way
NEAR_LIMITING = 0.98  # a joint within this fraction of a segment's duration may limit it after a move
TIE = 1e-12  # [s]
_OK = (ruckig.Result.Working, ruckig.Result.Finished)
INF = float("inf")


class JointTimes:
    """One-joint minimum durations (ruckig, one DOF) over the segments of one waypoint list, with the position
    limits screened by ruckig's extrema.

    Each (segment, joint) keeps its own ruckig input holding the current end states, so a search move sets
    the one value it changes (setting a ruckig input from Python costs more than the one-DOF solve)."""

    def __init__(self, limits: KinematicLimits, segments: int) -> None:
        self._ruckig = ruckig.Ruckig(1)
        self._trajectory = ruckig.Trajectory(1)
        self.inputs = [[self._input(limits, joint) for joint in range(limits.dof)] for _ in range(segments)]
        self._lower = (limits.lower - POSITION_TOLERANCE).tolist()
        self._upper = (limits.upper + POSITION_TOLERANCE).tolist()

    @staticmethod
    def _input(limits: KinematicLimits, joint: int) -> ruckig.InputParameter:
        given = ruckig.InputParameter(1)
        given.max_velocity = [float(limits.velocity[joint])]
        given.max_acceleration = [float(limits.acceleration[joint])]
        given.max_jerk = [float(limits.jerk[joint])]
        return given

    def load(self, i: int, joint: int, start: tuple[float, float, float], target: tuple[float, float, float]) -> None:
        """Set segment i's end states of ``joint`` ((q, qd, qdd) each)."""
        given = self.inputs[i][joint]
        given.current_position, given.current_velocity, given.current_acceleration = [start[0]], [start[1]], [start[2]]
        given.target_position, given.target_velocity, given.target_acceleration = [target[0]], [target[1]], [target[2]]

    def set_state(self, i: int, joint: int, kind: int, value: float) -> None:
        """Set the velocity (``kind`` 1) or acceleration (2) of ``joint`` at waypoint i, in the segments
        ending and starting there (of ``segments`` in all)."""
        if i > 0:
            given = self.inputs[i - 1][joint]
            if kind == 1:
                given.target_velocity = [value]
            else:
                given.target_acceleration = [value]
        if i < len(self.inputs):
            given = self.inputs[i][joint]
            if kind == 1:
                given.current_velocity = [value]
            else:
                given.current_acceleration = [value]

    def __call__(self, i: int, joint: int, at_least: float = 0.0, exact: bool = False) -> float:
        """Minimum duration [s] of ``joint`` over segment i between its loaded states inside its limits, inf if
        none. When the fastest motion leaves the position limits, a motion of ``at_least`` [s] (the segment's
        duration by the other joints, which a synchronised segment gives this joint anyway) is tried: its
        duration if it stays inside. ``exact`` checks the positions with the exact extrema of every
        constant-jerk phase instead of ruckig's (which can miss one)."""
        given = self.inputs[i][joint]
        duration = self._inside(given, joint, exact)
        if duration is None and at_least > 0:
            given.minimum_duration = at_least
            duration = self._inside(given, joint, exact)
            given.minimum_duration = None
        return INF if duration is None else duration

    def _inside(self, given: ruckig.InputParameter, joint: int, exact: bool) -> float | None:
        try:
            if self._ruckig.calculate(given, self._trajectory) not in _OK:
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
            return INF, INF  # a braking phase: outside the limits (as segments.py treats it)
        return phase_range(profile.t, profile.j, profile.p, profile.v, profile.a)


def phase_range(
    durations: list[float], jerk: list[float], position: list[float], velocity: list[float], acceleration: list[float]
) -> tuple[float, float]:
    """Smallest and largest position [rad] of one joint's constant-jerk phases (``position`` has the end
    position last): phase starts, the end and every turning point strictly inside a phase. The scalar form of
    :func:`swivel.trajectories.sampling_kernel.position_range_phases`, for the search's single profiles
    (where setting up arrays would cost more than the arithmetic)."""
    low = high = position[JERK_PHASES]
    for k in range(JERK_PHASES):
        p0 = position[k]
        low, high = min(low, p0), max(high, p0)
        duration = durations[k]
        if duration <= 0.0:
            continue
        j, a0, v0 = jerk[k], acceleration[k], velocity[k]
        if j == 0.0:
            roots: tuple[float, ...] = (-v0 / a0,) if a0 != 0.0 else ()
        else:
            disc = a0 * a0 - 2.0 * j * v0
            if disc < 0.0:
                continue
            root = math.sqrt(disc)
            roots = ((-a0 - root) / j, (-a0 + root) / j)
        for tau in roots:
            if 0.0 < tau < duration:
                value = p0 + tau * (v0 + tau * (a0 / 2.0 + tau * j / 6.0))
                low, high = min(low, value), max(high, value)
    return low, high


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
        self.load()
        self.table = [self._row(i) for i in range(len(points) - 1)]

    def _row(self, i: int) -> list[float]:
        row = [self.joint_time(i, j) for j in range(self.limits.dof)]
        for j, value in enumerate(row):  # joints feasible only at the others' duration
            if value == INF:
                row[j] = self.joint_time(i, j, max(row[:j] + row[j + 1 :]))
        return row

    def refresh(self, segments: set[int]) -> None:
        """Reload and recompute the table rows of ``segments`` (after their states or exactness changed)."""
        q, v, a = self.states
        for i in segments:
            for j in range(self.limits.dof):
                self.times.load(i, j, (q[j][i], v[j][i], a[j][i]), (q[j][i + 1], v[j][i + 1], a[j][i + 1]))
            self.table[i] = self._row(i)

    def load(self) -> None:
        """Put this search's states into the shared ruckig inputs (after another search used them)."""
        q, v, a = self.states
        for i in range(len(self.points) - 1):
            for j in range(self.limits.dof):
                self.times.load(i, j, (q[j][i], v[j][i], a[j][i]), (q[j][i + 1], v[j][i + 1], a[j][i + 1]))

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
        return self.times(i, joint, at_least, i in self.exact)

    def holds_velocity(self, i: int, joint: int) -> bool:
        """Whether the state at waypoint i is one a jerk-limited motion can pass without leaving the velocity
        limit: bringing its acceleration to zero forwards (else the next segment needs a braking phase, which
        leaves the limits) and backwards (else ruckig refuses the segment ending there, at a cost of a C++
        exception, ~10x a solve)."""
        acceleration = self.states[2][joint][i]
        drift = acceleration * abs(acceleration) / (2 * self.jerk[joint])
        velocity, bound = self.states[1][joint][i], self.bounds[0][joint]
        return bool(abs(velocity + drift) <= bound and abs(velocity - drift) <= bound)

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
        self.times.set_state(i, joint, kind, new_value)
        first, second = self.table[i - 1], self.table[i]
        old_total = max(first) + max(second)
        others_first = max(first[:joint] + first[joint + 1 :])
        before = self.joint_time(i - 1, joint, others_first)
        others_second = max(second[:joint] + second[joint + 1 :])
        # The second segment lasts at least as long as its other joints: skip its ruckig call when the first
        # already loses (neither a shorter total nor a tie is possible then).
        if before == INF or max(others_first, before) + others_second > old_total + TIE:
            values[i] = old_value
            self.times.set_state(i, joint, kind, old_value)
            return False
        after = self.joint_time(i, joint, others_second)
        new_total = max(others_first, before) + max(others_second, after)
        if new_total < old_total - TIE or (
            new_total <= old_total + TIE and first[joint] + second[joint] - before - after > TIE
        ):
            first[joint], second[joint] = before, after
            return True
        values[i] = old_value
        self.times.set_state(i, joint, kind, old_value)
        return False

    def freeze(self, i: int, joint: int) -> None:
        """Put ``joint`` at rest at waypoint i (then :meth:`refresh` the two segments around it)."""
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
    steps: dict[tuple[int, int, int], float] | None = None,
) -> None:
    """Pattern search on the limiting joints' interior states: each variable has its own step (a fraction
    of its limit), grown after a success (in the same direction first) and cut after a failure both ways,
    until every candidate's step is below MIN_STEP. ``steps`` ((kind, waypoint, joint) -> signed step,
    updated in place) resumes an earlier search: variables missing from it start at FIRST_STEP."""
    stop = time.perf_counter() + search_time
    steps = {} if steps is None else steps
    interior = len(search.points) - 2
    # Waypoints with something to do: an unconverged variable, or a neighbour moved (which changes the two
    # segments' table rows and so perhaps the candidates). Skipping the others gives the same search.
    pending = [False] + [True] * interior + [False]
    while any(pending):
        following = [False] * len(pending)
        for i in range(1, interior + 1):
            if not pending[i]:
                continue
            if deadline is not None:  # per waypoint: one pass over 1000 waypoints takes seconds
                deadline.check()
            if time.perf_counter() > stop:
                return
            active, moved = _sweep_waypoint(search, frozen, steps, i)
            following[i] = active
            if moved:
                following[i - 1] = following[i - 1] or i > 1
                pending[i + 1] = pending[i + 1] or i < interior
        pending = following


def _sweep_waypoint(
    search: StateSearch, frozen: set[tuple[int, int]], steps: dict[tuple[int, int, int], float], i: int
) -> tuple[bool, bool]:
    """One pattern-search pass over waypoint i's candidates; returns (any step still >= MIN_STEP, any move)."""
    active = moved = False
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
                    moved = True
                    break
            else:
                steps[key] = step * SHRINK
    return active, moved
